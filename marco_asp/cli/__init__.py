"""The command line: ``marco-asp`` (:mod:`.app`), one module per command
(:mod:`.commands`), the follower option group they share (:mod:`.options`), reading
inputs and writing outputs (:mod:`.inputs`, :mod:`.outputs`), and the faster allocator
for the commands that solve (:mod:`.allocator`).  The top of the pipeline."""

from .app import main

__all__ = ["main"]
