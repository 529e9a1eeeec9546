# Unit tests of the fsm area.
