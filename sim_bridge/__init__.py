"""The pybullet bridge (issue 11): plans executed in physics, predicted against observed.

- ``dimensions``: the scene's sizes and layout rules, data in ``rules/sim/household.yaml``;
- ``layout``: rooms on a grid from the door graph, walls and passages, furniture against
  the walls with the robot's stand points, a board on its host (pure geometry);
- ``scene``: the pybullet bodies (DIRECT mode, fixed step and solver iterations);
- ``routines``: the substrate's primitive actions, each judged by what it observes;
- ``observe``: the state read back from geometry as the planner's ``holds(...)`` atoms;
- ``execute``: a plan run step by step, predicted against observed;
- ``planning``: plans from the workbench's own planner.

pybullet stays in the ``[sim]`` extra and is imported only when a scene is built
(``_pybullet.bullet_client``); the rest of the workbench runs without it.
"""
