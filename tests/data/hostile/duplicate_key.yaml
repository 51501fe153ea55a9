# The shipped baseline with gravity_m_s2 given a second time, below (the Moon's): YAML
# keeps the last one silently; hamsas must refuse the file naming both lines.
# HAM-SAS baseline: the T060037-00 parameter table (sec. 2.3), SI units.
# Where the note's table and its text disagree, the choice is stated here and
# docs/seed-notes.md gives what each reading implies (numbers from `hamsas seed-notes`).
# Values marked [not in seed] are not given by the note; they are our documented assumptions.
schema_version: 1
name: baseline
description: T060037-00 (Boschi, Sannibale, De Salvo, Feb 2006) parameter table
gravity_m_s2: 9.81

frequency_grid:
  fmin_hz: 1.0e-3
  fmax_hz: 1.0e3
  points: 3000

# IP tuning variants. Table: 0.05 Hz; text (sec. 2.2, Figs. 5-7, 11): 30 mHz, and 20 mHz
# as the remedy variant. CHOICE: the text's two variants; 0.05 Hz is studied in seed-notes.
# The frequency is that of the IP alone with the whole payload rigid on the leg tops
# (k_ip = (2 pi f)^2 A, the report's "freeze all DOF but the IP" oscillator).
ip_variants:
  - name: ip30mhz
    frequency_hz: 0.03
  - name: ip20mhz
    frequency_hz: 0.02

optical_table:
  mass_kg: 906.0
  inertia_kg_m2: {xx: 254.3, yy: 531.6, zz: 306.0}

spring_box:
  mass_kg: 250.0
  inertia_zz_kg_m2: 200.0

gas:
  spacing_x_m: 1.1            # filters at x = +-0.55 m
  spacing_y_m: 0.9            # filters at y = +-0.45 m
  vertical:
    frequency_hz: 0.03        # table on the four filters, spring box held
    notch_frequency_hz: 20.0
    wand_counterweight_distance_m: 0.238   # pivot to counterweight, b
    counterweight_mass_kg: 0.1             # per filter and direction
    # Text: "quality factor ... about 3", viscous (sec. 2). With viscous Q = 3 the
    # response goes 1/f above f0*Q and reaches -60 dB near 10 Hz (the text's "saturation
    # about -60 dB"); hysteretic Q = 3 keeps 1/f^2, the -113 dB plateau and the notch.
    damping: {type: viscous, quality_factor: 3.0}
  horizontal:
    frequency_hz: 0.54        # "measured GAS horizontal resonance", spring box held
    notch_frequency_hz: 20.0
    wand_counterweight_distance_m: 0.242
    counterweight_mass_kg: 0.1
    damping: {type: viscous, quality_factor: 10.0}   # [not in seed]
  stiffness_scale:            # per filter (+x+y, -x+y, -x-y, +x-y); 1 = symmetric
    vertical: [1.0, 1.0, 1.0, 1.0]
    horizontal: [1.0, 1.0, 1.0, 1.0]

ip:
  # Table: "0.1 m, 1.105 m" between legs along x and y. 0.1 m looks like a typo for 1.1 m;
  # CHOICE: the table as written (it only moves the IP yaw mode; see seed-notes).
  spacing_x_m: 0.1
  spacing_y_m: 1.105
  length_m: 0.685             # IP total length, bottom flexure to leg top
  mass_kg: 2.858              # IP total mass (leg + counterweight bell)
  # Table: "position of the IP leg center of mass 0.534 m", reference not given.
  # CHOICE: measured from the top (0.151 m above the flexure, plausible with the bell at
  # the bottom): the little-pendulum mode then lands at ~94 Hz, near the text's 103 Hz;
  # from the bottom it would be ~36 Hz. The IP saturation is the same either way.
  centre_of_mass_m: 0.534
  centre_of_mass_measured_from: top
  inertia_kg_m2: {xx: 0.061, yy: 0.061, zz: 0.130}   # about the leg's centre of mass
  counterweight:              # extra tuning mass on the leg axis (the table's mass has the bell)
    mass_kg: 0.0
    position_m: -0.1          # above the bottom flexure; negative = below it
    # `hamsas tune` (the note's "most elegant" remedy: the IP notch on the 1.2 Hz mode)
    # changes this one, within these bounds [not in seed: what fits under a leg]:
    free: mass
    max_mass_kg: 10.0
    min_position_m: -0.3
  # Text: "very low quality factor" [value not in seed]. CHOICE: hysteretic, Q = 3 for the
  # IP mode: a flexure loss angle of ~8e-4 on the flexure stiffness gives Q = 3 once the
  # gravity anti-spring has cancelled all but 1/400 of it. A viscous Q = 3 dashpot to the
  # ground would fill the IP saturation plateau with a 1/f tail (-51 dB at 2 Hz instead of
  # the text's "about -65 dB above 2 Hz") and damp the little-pendulum mode to Q ~ 9,
  # against Fig. 5's undamped 103 Hz peak. See docs/seed-notes.md.
  damping: {type: hysteretic, quality_factor: 3.0}

little_pendulum:
  length_m: 0.030             # "upper small flex joint length"
  damping: {type: viscous, quality_factor: .inf}     # Fig. 5: "the 103 Hz Q was left to infinity"

# `hamsas noise` (T060037 secs. 4-5). Files: relative to this file's folder, else hamsas's
# shipped data/seismic/ (docs/noise.md says what each one is and where it comes from).
noise:
  frequency_grid:
    fmin_hz: 0.01             # the note's tilt band starts at 10 mHz
    fmax_hz: 40.0             # the note's reference spectra end at 40 Hz
    points: 2000
  ground:
    # The note: "the envelope of LLO and LHO reference spectra from 100 mHz to 40 Hz",
    # horizontal = vertical, "extrapolated [below] using Peterson's NLNM". The era's
    # reference tables are not public. CHOICE: the envelope of real LLO spectra (the Feb 2025
    # 90th percentile, horizontal, and the 2023-12-11 X, Y, Z measurement); no LHO data.
    site_spectra:
      - seismic/llo_ground_y_percentiles_2025-02.csv
      - seismic/llo_ground_xyz_2023-12-11.csv
    low_noise_model: seismic/peterson_nlnm.csv
    join_frequency_hz: 0.1
  tilt:
    # |theta| = 2 pi f |z| / c_R(f) for roll and pitch, in the note's 10 mHz - 40 Hz band.
    phase_velocity: seismic/rayleigh_phase_velocity.csv   # [assumed] dispersion, see file
    band_hz: [0.01, 40.0]
    scale: 1.0                # the note: the Rayleigh model "probably underestimates" tilt
    # The note shows a yaw ground spectrum without saying how it was made. CHOICE: plane
    # Love waves with the same phase velocity, |theta_z| = pi f |x| / c (or "zero").
    yaw: love
  requirement:
    file: seismic/ham_requirement.csv   # aLIGO HAM requirement (HAM_req.m, 2006 review)
    column: ham_req_m_per_rthz
    # The note: "the arm lever of the triple pendulum supporting frame is about 1 m", so the
    # angular requirement [rad/sqrt(Hz)] = the translation one / 1 m.
    lever_arm_m: 1.0

# `hamsas damp` (T060037 sec. 6, third remedy: "inertial damping or local relative viscous
# damping" of the 1.2 Hz mode, sensors and actuators in the spring box). [not in seed: all
# values below are assumed, typical of the instruments named; see docs/remedies.md]
feedback:
  sensor: inertial            # or relative (spring box to ground)
  gain_n_s_m: 3000.0          # velocity gain: a dashpot of this size in the loop's band
  highpass_hz: 0.3            # no DC force; below ~0.1 Hz the loop goes unstable at g = 3000
  lowpass_hz: 10.0            # second-order Butterworth: roll-off before the 94 Hz modes
  geophone:                   # an L-4C-like geophone: 1 Hz proof mass, damping ratio 0.7
    frequency_hz: 1.0
    damping_ratio: 0.7
  relative_noise:             # a capacitive/LVDT position sensor, flat
    asd_at_1hz_m_per_rthz: 1.0e-9
    slope: 0.0
  inertial_noise:             # geophone + preamp, displacement-equivalent, rising at low f
    asd_at_1hz_m_per_rthz: 1.0e-11
    slope: -3.0
gravity_m_s2: 1.62          # the Moon's: a duplicate key
