# handover_sim: the simulated world (filled below).
