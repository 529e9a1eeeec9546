# Unit tests of the vision area.
