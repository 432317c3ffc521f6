# route/s12.yaml: tension section S12 of models/route_20km_like.yaml (an IMITATION of a
# mainline route, not a real line; provenance of every number: that file's header and the comments here).
# 22 spans, 1283 m; its first mast at route chainage 12674 m.  Included by the route file, which uses
# only this file's catenary: block.  Positions are the section's own (from its first mast).
# Spans 1-3 are the overlap with S11 (arriving wire: anchor h + 0.5 m, then h + 0.2 m, then h).
# Spans 20-22 are the overlap with S13 (leaving wire: h, h, h + 0.2 m, anchor h + 0.5 m).

name: route-20km-like-s12

catenary:
  encumbrance_m: 1.2          # m    [assumed] as models/melton_like.yaml (the EN 50318 reference value)
  mast_height_m: 6.5          # m    [assumed] level masts, as models/melton_like.yaml (only differences matter)
  last_contact_height_m: 5.8  # m    [assumed] the leaving wire's end anchor, h + 0.5 m (route header)
  spans:                      # m    [assumed] mixed 50-65 m (route header); droppers 4.5 m from the masts, evenly between
    - {length_m: 55, contact_height_m: 5.8, droppers_m: [4.5, 16, 27.5, 39, 50.5]}   # anchor of the arriving wire, h + 0.5 m [assumed]
    - {length_m: 62, contact_height_m: 5.5, droppers_m: [4.5, 15.1, 25.7, 36.3, 46.9, 57.5]}   # h + 0.2 m at this mast [assumed] (overlap)
    - {length_m: 52, droppers_m: [4.5, 18.83, 33.17, 47.5]}
    - {length_m: 59, droppers_m: [4.5, 17, 29.5, 42, 54.5]}
    - {length_m: 56, droppers_m: [4.5, 16.25, 28, 39.75, 51.5]}
    - {length_m: 65, droppers_m: [4.5, 15.7, 26.9, 38.1, 49.3, 60.5]}
    - {length_m: 53, droppers_m: [4.5, 15.5, 26.5, 37.5, 48.5]}
    - {length_m: 60, droppers_m: [4.5, 17.25, 30, 42.75, 55.5]}
    - {length_m: 63, droppers_m: [4.5, 15.3, 26.1, 36.9, 47.7, 58.5]}
    - {length_m: 57, droppers_m: [4.5, 16.5, 28.5, 40.5, 52.5]}
    - {length_m: 65, droppers_m: [4.5, 15.7, 26.9, 38.1, 49.3, 60.5]}
    - {length_m: 54, droppers_m: [4.5, 15.75, 27, 38.25, 49.5]}
    - {length_m: 61, droppers_m: [4.5, 14.9, 25.3, 35.7, 46.1, 56.5]}
    - {length_m: 50, droppers_m: [4.5, 18.17, 31.83, 45.5]}
    - {length_m: 58, droppers_m: [4.5, 16.75, 29, 41.25, 53.5]}
    - {length_m: 64, droppers_m: [4.5, 15.5, 26.5, 37.5, 48.5, 59.5]}
    - {length_m: 55, droppers_m: [4.5, 16, 27.5, 39, 50.5]}
    - {length_m: 62, droppers_m: [4.5, 15.1, 25.7, 36.3, 46.9, 57.5]}
    - {length_m: 52, droppers_m: [4.5, 18.83, 33.17, 47.5]}
    - {length_m: 59, droppers_m: [4.5, 17, 29.5, 42, 54.5]}
    - {length_m: 56, droppers_m: [4.5, 16.25, 28, 39.75, 51.5]}
    - {length_m: 65, contact_height_m: 5.5, droppers_m: [4.5, 15.7, 26.9, 38.1, 49.3, 60.5]}   # h + 0.2 m at this mast [assumed] (overlap)
  contact_wire:
    tension_N: 16500          # N    [spec] as models/melton_like.yaml: "contact wire 120 mm^2, 16.5 kN"
    mass_kg_m: 1.07           # kg/m [spec] as models/melton_like.yaml
    youngs_modulus_Pa: 1.17e11   # Pa [spec] as models/melton_like.yaml
    area_m2: 1.2e-4           # m^2  [spec] as models/melton_like.yaml (solid round section for EI [assumed])
  messenger_wire:
    tension_N: 13000          # N    [spec] as models/melton_like.yaml: "messenger 65 mm^2, 13 kN"
    mass_kg_m: 0.6            # kg/m [spec] as models/melton_like.yaml
    youngs_modulus_Pa: 1.0e11 # Pa   [spec] as models/melton_like.yaml
    area_m2: 6.5e-5           # m^2  [spec] as models/melton_like.yaml
  droppers:
    stiffness_N_m: 1260000    # N/m  [spec] as models/melton_like.yaml
    mass_kg_m: 0.093          # kg/m [spec] as models/melton_like.yaml
    clamp_contact_kg: 0.15    # kg   [spec] as models/melton_like.yaml
    clamp_messenger_kg: 0.15  # kg   [spec] as models/melton_like.yaml
  steady_arm:
    mass_kg: 0.924            # kg   [spec] as models/melton_like.yaml
    stiffness_N_m: 0          # N/m  [assumed] as models/melton_like.yaml
  messenger_support:
    type: fixed               #      [assumed] as models/melton_like.yaml
  damping:                    #      [assumed] the EN 50318 reference values (models/en50318_2002.yaml), not
    alpha_1_s: 0.0125         # 1/s  Melton's printed beta 0.011 s, which that file flags as suspicious
    beta_s: 1.0e-4            # s
