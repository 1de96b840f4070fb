"""Linear analysis of a model: linearisation and modes (:mod:`.linearization`), critical speed
and hunting (:mod:`.stability`), the modes' names (:mod:`.mode_labels`) and shapes
(:mod:`.mode_shapes`)."""
