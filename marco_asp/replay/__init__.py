"""Replay: a solved plan carried out in the simulator, simple action by simple action
(:mod:`.executor`), each Verify judged from the simulator's own perception
(:mod:`.checker`), and maps with routes drawn as SVG pictures (:mod:`.render`)."""
