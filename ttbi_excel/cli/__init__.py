"""The ``ttbi`` command: one module per group of subcommands."""
