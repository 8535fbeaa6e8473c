"""The world the follower moves in: maps (:mod:`.maps`), the simulator with its
perception model (:mod:`.simulator`), and the corpus's route instructions on those maps
(:mod:`.corpus`).  The bottom stage of the pipeline: it imports no other stage."""
