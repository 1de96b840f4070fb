"""Control laws acting on the vehicle during a run: the car body's tilt controller
(:mod:`.tilt_control`) and the wheelsets' steering linkages (:mod:`.steering_linkage`)."""
