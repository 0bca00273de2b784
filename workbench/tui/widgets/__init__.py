"""The workbench's panes: the prompt, the dialogue, the KB tree, the plan, ASP and DRS."""
