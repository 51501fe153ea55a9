# The shipped tolerances with gas.stiffness_scale.vertical.* given a second time (below):
# YAML keeps the last one silently; hamsas must refuse the file naming both lines.
# Tolerances of HAM-SAS for `hamsas montecarlo` (schema: hamsas_cli/tolerances.py).
#
# T060037 sec. 7: "The next steps to improve the model is to progressively introduce some
# asymmetries to study tolerances on alignments and on the fabrication of specific parts."
# The note gives no numbers. EVERY WIDTH BELOW IS [assumed]: typical of machined and
# assembled parts of this size, to be replaced by measured ones. What each entry stands for:
#   alignments   -> where the GAS filters and IP legs sit, where the payload's centre of
#                   mass is (position offsets, metres);
#   fabrication  -> how stiff each GAS blade spring and IP flexure came out, and what the
#                   parts weigh (stiffness multipliers, masses, inertias).
#
# Each key is a dotted config path (list indices as numbers, '*' = every element of a list).
# normal: width = standard deviation; uniform: nominal +- width. `absolute` is in the key's
# unit, `relative` a fraction of the nominal value. Each element of a '*' list is drawn
# independently.
#
# The designed parts are built once, for the nominal configuration (docs/montecarlo.md):
# a heavier table does not get a stiffer GAS spring or IP flexure; it detunes them. The IP is
# the sensitive part: its net stiffness is ~1/400 of the flexure's (the gravity anti-spring
# cancels the rest), so 1 kg on the table removes ~35 % of it and ~2.9 kg make it unstable.
schema_version: 1
description: "[assumed] alignment and fabrication tolerances of HAM-SAS (T060037 sec. 7)"

parameters:
  # ---------------------------------------------------------------- alignments
  gas.position_offset_m.*.*:
    distribution: uniform
    absolute: 0.5e-3          # [assumed] +-0.5 mm: filter bolted to the spring box
    note: "GAS filter attachment points (x, y, z of each of the 4)"
  ip.position_offset_m.*.*:
    distribution: uniform
    absolute: 0.5e-3          # [assumed] +-0.5 mm: leg base on the support
    note: "IP leg positions (x, y, z of each of the 4)"
  optical_table.centre_of_mass_offset_m.0:
    distribution: normal
    absolute: 2.0e-3          # [assumed] 2 mm: payload balanced with ballast
    note: "payload centre of mass, x"
  optical_table.centre_of_mass_offset_m.1:
    distribution: normal
    absolute: 2.0e-3          # [assumed]
    note: "payload centre of mass, y"
  optical_table.centre_of_mass_offset_m.2:
    distribution: normal
    absolute: 5.0e-3          # [assumed] the height is less well known than the plan
    note: "payload centre of mass, z"

  # ---------------------------------------------------------------- fabrication
  gas.stiffness_scale.vertical.*:
    distribution: normal
    relative: 0.01            # [assumed] 1 %: blades matched and the filters tuned
    note: "vertical stiffness of each GAS filter"
  gas.stiffness_scale.horizontal.*:
    distribution: normal
    relative: 0.02            # [assumed] 2 %: horizontal stiffness is not tuned
    note: "horizontal stiffness of each GAS filter"
  ip.flexure_stiffness_scale.*:
    distribution: normal
    relative: 1.0e-4          # [assumed] leg-to-leg residual after tuning: 1e-4 of the
                              # flexure is ~4 % of a leg's net stiffness
    note: "flexure stiffness of each IP leg"
  optical_table.mass_kg:
    distribution: normal
    absolute: 0.3             # [assumed] 0.3 kg: residual after ballasting (~10 % of the
                              # IP net stiffness)
    note: "payload mass"
  spring_box.mass_kg:
    distribution: normal
    absolute: 0.3             # [assumed] weighed part
    note: "spring box mass"
  ip.mass_kg:
    distribution: normal
    relative: 0.005           # [assumed] 0.5 %, each leg the same
    note: "IP leg mass (leg + counterweight bell)"
  optical_table.inertia_kg_m2.xx:
    distribution: normal
    relative: 0.02            # [assumed] 2 %: computed from the payload layout
    note: "payload roll inertia"
  optical_table.inertia_kg_m2.yy:
    distribution: normal
    relative: 0.02            # [assumed]
    note: "payload pitch inertia"
  optical_table.inertia_kg_m2.zz:
    distribution: normal
    relative: 0.02            # [assumed]
    note: "payload yaw inertia"
  gas.stiffness_scale.vertical.*:
    distribution: uniform
    relative: 0.1
