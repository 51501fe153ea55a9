# The baseline with the GAS filters' vertical loss hysteretic instead of viscous.
# `hamsas config diff configs/baseline.yaml configs/examples/hysteretic_gas.yaml` lists
# what it changes; `hamsas config show configs/examples/hysteretic_gas.yaml` the result.
extends: baseline            # the baseline shipped with hamsas (configs/baseline.yaml)
name: hysteretic_gas         # required: a config that extends another names itself
description: T060037-00 baseline, GAS vertical loss hysteretic (structural) instead of viscous

gas:
  vertical:
    # Same Q = 3 at the 30 mHz resonance, other loss mechanism. Viscous: a dashpot to the
    # spring box, force ~ velocity, whose loss grows with frequency: above f0 * Q the
    # transmissibility falls only as 1/f, about -60 dB at 10 Hz (the note's "saturation").
    # Hysteretic (structural): a complex stiffness k (1 + i/Q), a loss angle 1/Q that does
    # not depend on frequency, as from internal friction in the blades (the anti-spring
    # that cancels most of their stiffness makes it large on the net k). No force grows
    # with velocity: the 1/f^2 fall, the saturation plateau (~ -113 dB) and the wand
    # notch at 20 Hz are kept.
    # The other keys of damping (quality_factor, viscous_fraction) come from the baseline.
    damping:
      type: hysteretic
