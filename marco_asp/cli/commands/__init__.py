"""One module per ``marco-asp`` command: ``add_arguments(parser)``, ``run(args) -> int``
and, where it has one, ``EPILOG``; the command table is :data:`marco_asp.cli.app.COMMANDS`."""
