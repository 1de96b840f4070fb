"""Running a model: its settled initial state (:mod:`.initial_state`) and the time series of a
solved run (:mod:`.recording`)."""
