"""The machine code of a run and the PreStep feed: numba compilation and its cache
(:mod:`.native_code`), the compiled contact connectors (:mod:`.compiled_contact`), the
connectors' joint-frame arithmetic (:mod:`.joint_frames`), the suspension elements' user
functions (:mod:`.element_functions`, recorded as Exudyn symbolic functions by
:mod:`.symbolic_functions`), the track ahead of the wheelsets (:mod:`.track_ahead`), track
frames along recorded paths (:mod:`.frames_along`) and the PreStep's one call per step
(:mod:`.step_feed`, :mod:`.pre_step_kernels`)."""
