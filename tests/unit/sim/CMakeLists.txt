# Unit tests of the sim area.
