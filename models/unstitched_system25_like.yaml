# unstitched_system25_like.yaml: the twin of models/stitched_system25_like.yaml with its stitch
# wires removed: the stitch droppers (4.5 m either side of each support) hang from the messenger
# instead, as a plain catenary's first droppers do; the contact wire, the messenger, their
# tensions, the other droppers, the pantograph and the run are the same.  It shows what the
# Y-stitch does (olesim elasticity; runs side by side).  It is NOT a published section: the
# wires, their tensions and the system height are public facts of System 25; the span and the
# dropper positions are picked for the stitched file and said why there.
#
# Where the numbers come from:
#   [spec]    a public fact of the system named beside it, quoted.
#   [assumed] picked for this file, said why.
# SI units throughout.  2-D model: stagger ignored.
#
# Geometry [assumed]: 10 spans of 60 m; droppers at 4.5 m from each inner support (the stitched
# twin's stitch droppers) and the stitched twin's six span droppers, 8 m apart from 10 m.
# Level masts, no pre-sag.

name: unstitched-system25-like

catenary:
  encumbrance_m: 1.8          # m    [spec] Bane NOR System 25: "system height 1.8 m"
  mast_height_m: 7.1          # m    [assumed] contact wire at 5.3 m, a usual nominal height, plus the system height
  spans:                      # m    [assumed] see the header: at the line's end masts the stitched twin has no stitch
    - {length_m: 60.0, droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0, 55.5]}                  # span 1
    - {repeat: 8, length_m: 60.0, droppers_m: [4.5, 10.0, 18.0, 26.0, 34.0, 42.0, 50.0, 55.5]}  # spans 2-9
    - {length_m: 60.0, droppers_m: [4.5, 10.0, 18.0, 26.0, 34.0, 42.0, 50.0]}                   # span 10
  wires:
    - name: contact
      role: contact
      tension_N: 15000        # N    [spec] System 25: "contact wire AC-120 CuAg at 15 kN"
      mass_kg_m: 1.07         # kg/m [assumed] 120 mm^2 of copper (8890 kg/m^3): 1.067 kg/m
      youngs_modulus_Pa: 1.2e11   # Pa [assumed] copper-silver contact wire, E = 120 GPa
      area_m2: 1.2e-4         # m^2  [spec] "AC-120": 120 mm^2; EI = E A^2 / (4 pi) = 138 N m^2 (solid round section [assumed])
    - name: messenger
      role: messenger
      tension_N: 15000        # N    [spec] System 25: "messenger Bz II 70 mm^2 at 15 kN"
      mass_kg_m: 0.62         # kg/m [assumed] 70 mm^2 of bronze (8900 kg/m^3): 0.623 kg/m
      youngs_modulus_Pa: 1.0e11   # Pa [assumed] bronze, E = 100 GPa (the Melton messenger's, models/melton_like.yaml)
      area_m2: 7.0e-5         # m^2  [spec] "70 mm^2"; EI = 39 N m^2 as a solid section [assumed]: a stranded wire is
                              #      less stiff in bending, and the messenger's EI has little influence
  droppers:
    stiffness_N_m: 100000     # N/m  [assumed] the EN 50318 reference dropper (models/en50318_2002.yaml)
    mass_kg_m: 0.09           # kg/m [assumed] a 10 mm^2 bronze dropper wire (8900 kg/m^3)
    clamp_contact_kg: 0.15    # kg   [assumed] the Melton contact-wire clamp (models/melton_like.yaml)
    clamp_messenger_kg: 0.15  # kg   [assumed] the Melton messenger clamp
  steady_arm:
    mass_kg: 1.0              # kg   [assumed] the EN 50318 reference value
    stiffness_N_m: 0          # N/m  [assumed] no vertical stiffness, as the EN 50318 reference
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
    contact_stiffness_N_m: 50000    # N/m
    offset_m: 0                     # m

simulation:
  speed_kmh: 250              # km/h [spec] System 25: 250 km/h
  start_x_m: 0                # m    [assumed]
  sample_hz: 1000             # Hz   [assumed] the EN 50318 reference's
  window_m: [240, 360]        # m    [assumed] spans 5 and 6, as the EN 50318 reference
  filter: fft                 #      [assumed] EN 50318's 20 Hz low pass
  cutoff_hz: 20               # Hz   [assumed]
  element_max_m: 0.25         # m    [assumed] numerical choice of olesim, as the reference model
  rtol: 1.0e-5                # -    [assumed] numerical choice of olesim
  atol_m: 1.0e-7              # m    [assumed] numerical choice of olesim
  integrator: ida             #      [assumed] numerical choice of olesim
  newmark_dt_s: 1.0e-3        # s    [assumed] numerical choice of olesim
  hht_alpha: 0                # -    [assumed] numerical choice of olesim

# fatigue: the wires' sections for their stresses (optional); every number [assumed], as the stitched twin's.
fatigue:
  contact_wire:
    area_m2: 1.2e-4           # m^2  [assumed] AC-120: 120 mm^2
    fibre_m: 6.18e-3          # m    [assumed] radius of a round section of 120 mm^2, sqrt(A / pi)
    youngs_modulus_Pa: 1.2e11 # Pa   [assumed] as catenary.wires (contact)
  messenger_wire:
    area_m2: 7.0e-5           # m^2  [assumed] Bz II 70: 70 mm^2
    fibre_m: 4.72e-3          # m    [assumed] radius of a round section of 70 mm^2
    youngs_modulus_Pa: 1.0e11 # Pa   [assumed] bronze
