# stitched_system25_like.yaml: a stitched high-speed catenary imitating Bane NOR's System 25
# (Norway, 250 km/h): a Y-stitch at every support -- a short stitch wire clamped to the
# messenger either side of the support, carrying the contact wire there by a stitch dropper on
# each side -- so that the contact wire's elasticity at the support comes close to mid-span's.
# Its twin without the stitch wires, otherwise the same wires, tensions and droppers, is
# models/unstitched_system25_like.yaml.  It is NOT a published section: the wires, their
# tensions and the system height are public facts of System 25; the span, the stitch wire's
# length and the dropper positions are picked for this file and said why.
#
# Where the numbers come from:
#   [spec]    a public fact of the system named beside it, quoted.
#   [assumed] picked for this file, said why.
# SI units throughout.  2-D model: stagger ignored.
#
# Geometry [assumed]: 10 spans of 60 m (DB's Re 250, a comparable 250 km/h design, uses 18 m
# stitch wires on spans of 55-65 m); stitch wires of 18 m, clamped 9 m either side of each inner
# support; one stitch dropper each side, halfway between the support and the clamp (4.5 m);
# six span droppers 8 m apart, the first 10 m from the support, just beyond the stitch clamp.
# Level masts, no pre-sag.

name: stitched-system25-like

catenary:
  encumbrance_m: 1.8          # m    [spec] Bane NOR System 25: "system height 1.8 m"
  mast_height_m: 7.1          # m    [assumed] contact wire at 5.3 m, a usual nominal height, plus the system height
  spans:
    - repeat: 10              # -    [assumed] ten spans, as the EN 50318 reference case
      length_m: 60.0          # m    [assumed] see the header
      droppers_m: [10.0, 18.0, 26.0, 34.0, 42.0, 50.0]   # m [assumed] see the header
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
    - name: stitch
      role: stitch
      tension_N: 2800         # N    [spec] System 25: "stitch wire Bz II 35 mm^2 at 2.8 kN"
      mass_kg_m: 0.31         # kg/m [assumed] 35 mm^2 of bronze (8900 kg/m^3): 0.312 kg/m
      youngs_modulus_Pa: 1.0e11   # Pa [assumed] bronze, as the messenger
      area_m2: 3.5e-5         # m^2  [spec] "35 mm^2"; EI = 9.7 N m^2 as a solid section [assumed]
      length_m: 18            # m    [assumed] DB Re 250 / Re 330 practice: "18 m stitch wires on 55-65 m spans"
      supports: all           # -    [assumed] a Y-stitch at every inner support
      droppers_m: [-4.5, 4.5] # m    [assumed] one stitch dropper each side, from the support (see the header)
  droppers:                   # span droppers and, by default, the stitch droppers
    stiffness_N_m: 100000     # N/m  [assumed] the EN 50318 reference dropper (models/en50318_2002.yaml)
    mass_kg_m: 0.09           # kg/m [assumed] a 10 mm^2 bronze dropper wire (8900 kg/m^3)
    clamp_contact_kg: 0.15    # kg   [assumed] the Melton contact-wire clamp (models/melton_like.yaml)
    clamp_messenger_kg: 0.15  # kg   [assumed] the Melton messenger clamp; on a stitch dropper: its clamp on the stitch wire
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

# fatigue: the wires' sections for their stresses (optional); every number [assumed]. No S-N curve
# is given (dropper_sn, contact_wire_sn): without a source for one, damage is left out (null).
fatigue:
  contact_wire:               # section for sigma = T/A + E c w'' at the bottom fibre
    area_m2: 1.2e-4           # m^2  [assumed] AC-120: 120 mm^2
    fibre_m: 6.18e-3          # m    [assumed] radius of a round section of 120 mm^2, sqrt(A / pi); a grooved wire's differs
    youngs_modulus_Pa: 1.2e11 # Pa   [assumed] as catenary.wires (contact)
  messenger_wire:             # its stress at the supports (a stranded wire: a nominal bottom-fibre figure)
    area_m2: 7.0e-5           # m^2  [assumed] Bz II 70: 70 mm^2
    fibre_m: 4.72e-3          # m    [assumed] radius of a round section of 70 mm^2
    youngs_modulus_Pa: 1.0e11 # Pa   [assumed] bronze
  stitch_wire:                # its stress at its clamps, droppers and the support (stitch_stress.csv)
    area_m2: 3.5e-5           # m^2  [assumed] Bz II 35: 35 mm^2
    fibre_m: 3.34e-3          # m    [assumed] radius of a round section of 35 mm^2
    youngs_modulus_Pa: 1.0e11 # Pa   [assumed] bronze
