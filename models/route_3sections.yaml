# route_3sections.yaml: a TEST model, not a line: three tension sections of 8 spans x 60 m
# joined by two 2-span overlaps, built on the EN 50318:2002 reference case's data (wires, droppers,
# dropper positions, pantograph: models/en50318_2002.yaml, provenance as there, [spec] / [assumed]).
# It exists to test the route reader and the route integrator on something small (1200 m).
#
# Chainage (m from S1's first mast): S1 0-480, S2 360-840, S3 720-1200; overlaps 360-480 and
# 720-840 (masts A, B, C = 360, 420, 480 and 720, 780, 840); every section keeps 4 spans its own.
#
# Overlap geometry [assumed] (2-D: the wires' lateral offset, the stagger, is ignored).  Running
# height h = mast 6.5 m - encumbrance 1.2 m = 5.3 m.  In each overlap the leaving section's wire
# is at h at the overlap's first mast A, rises to h + 0.2 m at the middle mast B (its steady arm)
# and to h + 0.5 m at C, its end anchor; the arriving section's wire mirrors it: h + 0.5 m at A
# (its end anchor), h + 0.2 m at B, h at C.  The two wires therefore meet at the same height,
# h + 0.2 m, in the middle of the overlap (with two spans that is the middle mast B): before B the
# leaving wire is the lower one, after B the arriving one, and the pantograph passes from one to
# the other there, touching both near B.  Why this one: it is the literal mirror image that makes
# the passage symmetric (the same in either direction of running), and a 0.5 m rise to the
# anchors keeps the out-of-running wire clear of the head (0.3 m above it at the far mast).  The
# head rises 0.2 m over a span (3.3 per mille), steeper than a high-speed design would allow: a
# test geometry.  No pre-sag, as the reference.

name: route-3sections

route:
  sections:
  - name: S1
    catenary:
      encumbrance_m: 1.2                   # m [spec] as the reference
      mast_height_m: 6.5                   # m [assumed] as the reference (only differences matter)
      last_contact_height_m: 5.8           # m [assumed] the overlap geometry (header): the leaving wire's anchor, +0.5 m
      spans:                               # 8 x 60 m [spec] the reference span, 9 droppers at its positions [spec]
        - {repeat: 6, length_m: 60.0, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # masts 0-6 at running height (default contact_height_m: 6.5 - 1.2 m)
        - {length_m: 60.0, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # mast 6 = the overlap's first mast A: running height
        - {length_m: 60.0, contact_height_m: 5.5, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # m [assumed] mast 7 = B: the leaving wire at h + 0.2 m
      contact_wire: {tension_N: 20000, mass_kg_m: 1.35, EI_Nm2: 195}       # N, kg/m [spec], N m^2 [assumed]: EN 50318 reference (models/en50318_2002.yaml)
      messenger_wire: {tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}     # N, kg/m [spec], N m^2 [assumed]: as the reference
      droppers: {stiffness_N_m: 100000, mass_kg_m: 0, clamp_contact_kg: 0, clamp_messenger_kg: 0}   # N/m, kg/m, kg [spec]: as the reference
      steady_arm: {mass_kg: 1.0, stiffness_N_m: 0}                         # kg, N/m [assumed]: as the reference
      messenger_support: {type: fixed}                                     # [assumed]: as the reference
      damping: {alpha_1_s: 0.0125, beta_s: 1.0e-4}                         # 1/s, s [assumed]: as the reference
  - name: S2
    overlap_spans: 2                     # spans [assumed] shared with the previous section: a 2-span overlap
    catenary:
      encumbrance_m: 1.2                   # m [spec] as the reference
      mast_height_m: 6.5                   # m [assumed] as the reference (only differences matter)
      last_contact_height_m: 5.8           # m [assumed] the overlap geometry (header): the leaving wire's anchor, +0.5 m
      spans:                               # 8 x 60 m [spec] the reference span, 9 droppers at its positions [spec]
        - {length_m: 60.0, contact_height_m: 5.8, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # m [assumed] its first mast = A of the overlap: the arriving wire's anchor, h + 0.5 m
        - {length_m: 60.0, contact_height_m: 5.5, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # m [assumed] B: h + 0.2 m, the wires meet
        - {repeat: 4, length_m: 60.0, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # C onwards at running height
        - {length_m: 60.0, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # mast 6 = A of the next overlap: running height
        - {length_m: 60.0, contact_height_m: 5.5, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # m [assumed] B of the next overlap: the leaving wire at h + 0.2 m
      contact_wire: {tension_N: 20000, mass_kg_m: 1.35, EI_Nm2: 195}       # N, kg/m [spec], N m^2 [assumed]: EN 50318 reference (models/en50318_2002.yaml)
      messenger_wire: {tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}     # N, kg/m [spec], N m^2 [assumed]: as the reference
      droppers: {stiffness_N_m: 100000, mass_kg_m: 0, clamp_contact_kg: 0, clamp_messenger_kg: 0}   # N/m, kg/m, kg [spec]: as the reference
      steady_arm: {mass_kg: 1.0, stiffness_N_m: 0}                         # kg, N/m [assumed]: as the reference
      messenger_support: {type: fixed}                                     # [assumed]: as the reference
      damping: {alpha_1_s: 0.0125, beta_s: 1.0e-4}                         # 1/s, s [assumed]: as the reference
  - name: S3
    overlap_spans: 2                     # spans [assumed] shared with the previous section: a 2-span overlap
    catenary:
      encumbrance_m: 1.2                   # m [spec] as the reference
      mast_height_m: 6.5                   # m [assumed] as the reference (only differences matter)
      spans:                               # 8 x 60 m [spec] the reference span, 9 droppers at its positions [spec]
        - {length_m: 60.0, contact_height_m: 5.8, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # m [assumed] A: the arriving wire's anchor, h + 0.5 m
        - {length_m: 60.0, contact_height_m: 5.5, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # m [assumed] B: h + 0.2 m, the wires meet
        - {repeat: 6, length_m: 60.0, droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]}   # C onwards at running height, to its end anchor at h (default last_contact_height_m)
      contact_wire: {tension_N: 20000, mass_kg_m: 1.35, EI_Nm2: 195}       # N, kg/m [spec], N m^2 [assumed]: EN 50318 reference (models/en50318_2002.yaml)
      messenger_wire: {tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}     # N, kg/m [spec], N m^2 [assumed]: as the reference
      droppers: {stiffness_N_m: 100000, mass_kg_m: 0, clamp_contact_kg: 0, clamp_messenger_kg: 0}   # N/m, kg/m, kg [spec]: as the reference
      steady_arm: {mass_kg: 1.0, stiffness_N_m: 0}                         # kg, N/m [assumed]: as the reference
      messenger_support: {type: fixed}                                     # [assumed]: as the reference
      damping: {alpha_1_s: 0.0125, beta_s: 1.0e-4}                         # 1/s, s [assumed]: as the reference

pantographs:                          # the EN 50318 reference pantograph (models/en50318_2002.yaml)
  - masses_kg: [7.2, 15.0]            # kg    [assumed] head, frame
    stiffness_N_m: [4200, 50]         # N/m   [assumed] head suspension, frame suspension
    damping_Ns_m: [10, 90]            # N s/m [assumed]
    static_force_N: 120               # N     [spec] on the frame
    static_force_mass: 1              # -     [spec] the frame
    contact_stiffness_N_m: 50000      # N/m   [spec] penalty spring, compression only

simulation:
  speed_kmh: 250                      # km/h [spec] the reference case's first speed
  start_x_m: 0                        # m    route chainage [assumed] from S1's first mast
  window_m: [300, 900]                # m    route chainage [assumed]: both overlaps (360-480, 720-840) and S2 between
  sample_hz: 1000                     # Hz   [spec] as the reference
  filter: fft                         #      [spec] as the reference
  cutoff_hz: 20                       # Hz   [spec] as the reference
  element_max_m: 0.25                 # m    [assumed] as the reference
  integrator: newmark                 #      [assumed] the route integrator's (ole_route_simulate: Newmark)
  newmark_dt_s: 1.0e-3                # s    [assumed] as the reference file's Newmark step
