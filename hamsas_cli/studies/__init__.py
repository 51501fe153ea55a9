"""Floor 5: design studies on the model -- the counterweight notch (tune), velocity damping
(damp), parameter sweeps, and what each reading of the note implies (readings)."""
