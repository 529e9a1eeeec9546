# handover_sim_camera: the simulated eye-in-hand RGB-D camera; filled by the visual-servo issue.
