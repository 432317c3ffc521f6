# twin_contact_like.yaml: a catenary with twin contact wires, as DC lines use to carry their large
# currents: two contact wires side by side (in this 2-D model at the same position), held by the
# same dropper clamps and steady arms, each touched by the pantograph's head with its own penalty
# contact; the contact force is the sum of the two (each wire's share in contact.csv).  It is NOT
# a published section: every number is picked for this file and said why.
#
# Where the numbers come from:
#   [assumed] picked for this file, said why.
# SI units throughout.  2-D model: stagger and the wires' lateral spacing ignored.
#
# Geometry [assumed]: 10 spans of 60 m, six droppers per span 10 m apart, the first 5 m from the
# mast; level, no pre-sag.

name: twin-contact-like

catenary:
  encumbrance_m: 1.4          # m    [assumed] a usual system height
  mast_height_m: 6.7          # m    [assumed] contact wires at 5.3 m (only differences matter)
  spans:
    - repeat: 10              # -    [assumed] ten spans, as the EN 50318 reference case
      length_m: 60.0          # m    [assumed]
      droppers_m: [5.0, 15.0, 25.0, 35.0, 45.0, 55.0]   # m [assumed] see the header
  wires:
    - name: contact_a
      role: contact
      tension_N: 10000        # N    [assumed] 10 kN on each of two 100 mm^2 contact wires
      mass_kg_m: 0.89         # kg/m [assumed] 100 mm^2 of copper (8890 kg/m^3): 0.889 kg/m
      youngs_modulus_Pa: 1.2e11   # Pa [assumed] a copper contact wire
      area_m2: 1.0e-4         # m^2  [assumed] 100 mm^2; EI = E A^2 / (4 pi) = 95 N m^2 (solid round section)
    - name: contact_b
      role: contact
      tension_N: 10000        # N    [assumed] as contact_a
      mass_kg_m: 0.89         # kg/m [assumed] as contact_a
      youngs_modulus_Pa: 1.2e11   # Pa [assumed] as contact_a
      area_m2: 1.0e-4         # m^2  [assumed] as contact_a
    - name: messenger
      role: messenger
      tension_N: 16000        # N    [assumed] a 120 mm^2 copper messenger at 16 kN
      mass_kg_m: 1.07         # kg/m [assumed] 120 mm^2 of copper: 1.07 kg/m
      EI_Nm2: 100             # N m^2 [assumed] a stranded wire: little influence
  droppers:
    stiffness_N_m: 100000     # N/m  [assumed] as the EN 50318 reference dropper
    mass_kg_m: 0.09           # kg/m [assumed] a 10 mm^2 dropper wire
    clamp_contact_kg: 0.3     # kg   [assumed] one clamp holding both contact wires: twice a single wire's 0.15 kg
    clamp_messenger_kg: 0.15  # kg   [assumed] as the Melton messenger clamp (models/melton_like.yaml)
  steady_arm:
    mass_kg: 1.5              # kg   [assumed] a twin registration arm: more than a single wire's 1 kg
    stiffness_N_m: 0          # N/m  [assumed] no vertical stiffness
  messenger_support:
    type: fixed               #      [assumed] vertically fixed at every mast
  damping:                    #      [assumed] the EN 50318 reference's Rayleigh damping
    alpha_1_s: 0.0125         # 1/s  [assumed]
    beta_s: 1.0e-4            # s    [assumed]
  gravity_m_s2: 9.81          # m/s^2 [assumed] standard gravity

pantographs:                  # [assumed] the EN 50318:2002 reference pantograph (models/en50318_2002.yaml)
  - masses_kg: [7.2, 15.0]          # kg
    stiffness_N_m: [4200, 50]       # N/m
    damping_Ns_m: [10, 90]          # N s/m
    static_force_N: 120             # N
    static_force_mass: 1            # -
    aero_coeff_Ns2_m2: 0            # N s^2/m^2
    contact_stiffness_N_m: 50000    # N/m   [assumed] the reference penalty spring, on each contact wire
    offset_m: 0                     # m

simulation:
  speed_kmh: 160              # km/h [assumed] a usual DC main line's speed
  start_x_m: 0                # m    [assumed]
  sample_hz: 1000             # Hz   [assumed]
  window_m: [240, 360]        # m    [assumed] spans 5 and 6
  filter: fft                 #      [assumed] EN 50318's 20 Hz low pass
  cutoff_hz: 20               # Hz   [assumed]
  element_max_m: 0.25         # m    [assumed] numerical choice of olesim
  rtol: 1.0e-5                # -    [assumed] numerical choice of olesim
  atol_m: 1.0e-7              # m    [assumed] numerical choice of olesim
  integrator: ida             #      [assumed] numerical choice of olesim
  newmark_dt_s: 1.0e-3        # s    [assumed] numerical choice of olesim
  hht_alpha: 0                # -    [assumed] numerical choice of olesim
