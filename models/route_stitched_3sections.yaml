# route_stitched_3sections.yaml: a TEST route of stitched tension sections: three sections of 8
# spans x 60 m of the stitched System 25 imitation (models/stitched_system25_like.yaml: wires,
# tensions, droppers, stitch wires, provenance as there), joined by two 2-span overlaps with the
# geometry of models/route_3sections.yaml (its header: the leaving wire rises 0.2 m at the overlap's
# middle mast and 0.5 m to its anchor, the arriving one mirrored).  Each section has a stitch wire at
# every one of its inner supports.  It exists to run a route whose sections are stitched; it is not
# a line.
#
# Chainage (m from S1's first mast): S1 0-480, S2 360-840, S3 720-1200; overlaps 360-480, 720-840.

name: route-stitched-3sections

route:
  sections:
  - name: S1
    catenary:
      encumbrance_m: 1.8                   # m [spec] System 25's system height
      mast_height_m: 7.1                   # m [assumed] as the stitched model
      last_contact_height_m: 5.8           # m [assumed] the overlap geometry: the leaving wire's anchor, +0.5 m
      spans:
        - {repeat: 7, length_m: 60.0, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # masts 0-6 at running height (5.3 m)
        - {length_m: 60.0, contact_height_m: 5.5, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # m [assumed] mast 7: the leaving wire at h + 0.2 m
      wires:                               # [spec]/[assumed] as models/stitched_system25_like.yaml (provenance there)
        - {name: contact, role: contact, tension_N: 15000, mass_kg_m: 1.07, youngs_modulus_Pa: 1.2e11, area_m2: 1.2e-4}
        - {name: messenger, role: messenger, tension_N: 15000, mass_kg_m: 0.62, youngs_modulus_Pa: 1.0e11, area_m2: 7.0e-5}
        - {name: stitch, role: stitch, tension_N: 2800, mass_kg_m: 0.31, youngs_modulus_Pa: 1.0e11, area_m2: 3.5e-5,
           length_m: 18, supports: all, droppers_m: [-4.5, 4.5]}   # a Y-stitch at every inner support of the section
      droppers: {stiffness_N_m: 100000, mass_kg_m: 0.09, clamp_contact_kg: 0.15, clamp_messenger_kg: 0.15}   # as the stitched model
      steady_arm: {mass_kg: 1.0, stiffness_N_m: 0}                         # kg, N/m [assumed]: as the stitched model
      messenger_support: {type: fixed}                                     # [assumed]: as the stitched model
      damping: {alpha_1_s: 0.0125, beta_s: 1.0e-4}                         # 1/s, s [assumed]: as the stitched model
  - name: S2
    overlap_spans: 2                     # spans [assumed] shared with the previous section
    catenary:
      encumbrance_m: 1.8                   # m [spec] as S1
      mast_height_m: 7.1                   # m [assumed] as S1
      last_contact_height_m: 5.8           # m [assumed] the leaving wire's anchor, +0.5 m
      spans:
        - {length_m: 60.0, contact_height_m: 5.8, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # m [assumed] the arriving wire's anchor, h + 0.5 m
        - {length_m: 60.0, contact_height_m: 5.5, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # m [assumed] h + 0.2 m, the wires meet
        - {repeat: 5, length_m: 60.0, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # at running height
        - {length_m: 60.0, contact_height_m: 5.5, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # m [assumed] the leaving wire at h + 0.2 m
      wires:                               # [spec]/[assumed] as models/stitched_system25_like.yaml (provenance there)
        - {name: contact, role: contact, tension_N: 15000, mass_kg_m: 1.07, youngs_modulus_Pa: 1.2e11, area_m2: 1.2e-4}
        - {name: messenger, role: messenger, tension_N: 15000, mass_kg_m: 0.62, youngs_modulus_Pa: 1.0e11, area_m2: 7.0e-5}
        - {name: stitch, role: stitch, tension_N: 2800, mass_kg_m: 0.31, youngs_modulus_Pa: 1.0e11, area_m2: 3.5e-5,
           length_m: 18, supports: all, droppers_m: [-4.5, 4.5]}   # a Y-stitch at every inner support of the section
      droppers: {stiffness_N_m: 100000, mass_kg_m: 0.09, clamp_contact_kg: 0.15, clamp_messenger_kg: 0.15}   # as the stitched model
      steady_arm: {mass_kg: 1.0, stiffness_N_m: 0}                         # kg, N/m [assumed]: as the stitched model
      messenger_support: {type: fixed}                                     # [assumed]: as the stitched model
      damping: {alpha_1_s: 0.0125, beta_s: 1.0e-4}                         # 1/s, s [assumed]: as the stitched model
  - name: S3
    overlap_spans: 2                     # spans [assumed] shared with the previous section
    catenary:
      encumbrance_m: 1.8                   # m [spec] as S1
      mast_height_m: 7.1                   # m [assumed] as S1
      spans:
        - {length_m: 60.0, contact_height_m: 5.8, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # m [assumed] the arriving wire's anchor, h + 0.5 m
        - {length_m: 60.0, contact_height_m: 5.5, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # m [assumed] h + 0.2 m
        - {repeat: 6, length_m: 60.0, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}   # at running height, to its end anchor at h
      wires:                               # [spec]/[assumed] as models/stitched_system25_like.yaml (provenance there)
        - {name: contact, role: contact, tension_N: 15000, mass_kg_m: 1.07, youngs_modulus_Pa: 1.2e11, area_m2: 1.2e-4}
        - {name: messenger, role: messenger, tension_N: 15000, mass_kg_m: 0.62, youngs_modulus_Pa: 1.0e11, area_m2: 7.0e-5}
        - {name: stitch, role: stitch, tension_N: 2800, mass_kg_m: 0.31, youngs_modulus_Pa: 1.0e11, area_m2: 3.5e-5,
           length_m: 18, supports: all, droppers_m: [-4.5, 4.5]}   # a Y-stitch at every inner support of the section
      droppers: {stiffness_N_m: 100000, mass_kg_m: 0.09, clamp_contact_kg: 0.15, clamp_messenger_kg: 0.15}   # as the stitched model
      steady_arm: {mass_kg: 1.0, stiffness_N_m: 0}                         # kg, N/m [assumed]: as the stitched model
      messenger_support: {type: fixed}                                     # [assumed]: as the stitched model
      damping: {alpha_1_s: 0.0125, beta_s: 1.0e-4}                         # 1/s, s [assumed]: as the stitched model

pantographs:                          # the EN 50318 reference pantograph (models/en50318_2002.yaml)
  - masses_kg: [7.2, 15.0]            # kg    [assumed] head, frame
    stiffness_N_m: [4200, 50]         # N/m   [assumed] head suspension, frame suspension
    damping_Ns_m: [10, 90]            # N s/m [assumed]
    static_force_N: 120               # N     [spec] on the frame (the reference's)
    static_force_mass: 1              # -     [spec] the frame
    contact_stiffness_N_m: 50000      # N/m   [spec] penalty spring, compression only (the reference's)

simulation:
  speed_kmh: 250                      # km/h [spec] System 25's speed
  start_x_m: 0                        # m    route chainage [assumed] from S1's first mast
  window_m: [300, 900]                # m    route chainage [assumed]: both overlaps and S2 between
  sample_hz: 1000                     # Hz   [assumed] as the stitched model
  filter: fft                         #      [assumed] as the stitched model
  cutoff_hz: 20                       # Hz   [assumed] as the stitched model
  element_max_m: 0.25                 # m    [assumed] as the stitched model
  integrator: newmark                 #      [assumed] the route integrator's
  newmark_dt_s: 1.0e-3                # s    [assumed] as the stitched model
