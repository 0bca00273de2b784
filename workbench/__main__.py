"""Run the CLI as ``python -m kejia.workbench``."""

from kejia.workbench.cli import main

main()
