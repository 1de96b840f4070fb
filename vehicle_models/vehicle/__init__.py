"""What the parameter sets say, as numbers for the models (no Exudyn): where the bodies sit and
what static load each suspension stage carries (:mod:`.layout`), the wheel-rail contact and
track support parameters (:mod:`.wheel_rail`) and the suspension's force laws
(:mod:`.suspension_laws`)."""
