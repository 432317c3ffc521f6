# compound_like.yaml: a compound catenary imitating the heavy compound catenary of the Japanese
# Shinkansen: an auxiliary messenger between the messenger and the contact wire, hung from the
# messenger by droppers and carrying the contact wire by short hangers, so that the contact
# wire's elasticity varies little along the span.  It is NOT a published section: the three
# wires and the total tension are public facts; the split of the tension, the masses, the span
# and the dropper and hanger positions are picked for this file and said why.
#
# Where the numbers come from:
#   [spec]    a public fact, its source named beside it, quoted.
#   [assumed] picked for this file, said why.
# SI units throughout.  2-D model: stagger ignored.
#
# Source of the facts: K. Ikeda, K. Kumagai, "Simplification of structure of Shinkansen overhead
# contact lines", JR East Technical Review 36 (2016): "the standard overhead contact line system
# for the Shinkansen is compound catenary equipment", "the auxiliary catenary wire between the
# messenger wire and the contact wire functions as a buffer and reduces fluctuation of the spring
# constant of the contact wire", "total tension of OCLs (53.9 kN for the Shinkansen)".
# Geometry [assumed]: 10 spans of 50 m; droppers from the messenger to the auxiliary every 10 m,
# hangers from the auxiliary to the contact wire every 5 m, none at the masts; level, no pre-sag.

name: compound-like

catenary:
  encumbrance_m: 1.5          # m    [assumed] messenger support above the contact wire; a usual compound catenary's
  mast_height_m: 6.5          # m    [assumed] contact wire at 5.0 m (only differences matter)
  spans:
    - repeat: 10              # -    [assumed] ten spans, as the EN 50318 reference case
      length_m: 50.0          # m    [assumed] a usual Shinkansen span
      droppers_m: [5.0, 15.0, 25.0, 35.0, 45.0]                                # m [assumed] messenger to auxiliary, every 10 m
      hangers_m: [2.5, 7.5, 12.5, 17.5, 22.5, 27.5, 32.5, 37.5, 42.5, 47.5]     # m [assumed] auxiliary to contact wire, every 5 m
  wires:
    - name: messenger
      role: messenger
      tension_N: 24500        # N    [assumed] the heavy compound catenary's split of the [spec] "total tension 53.9 kN":
                              #      24.5 kN messenger, 14.7 kN auxiliary, 14.7 kN contact wire
      mass_kg_m: 1.41         # kg/m [assumed] 180 mm^2 of steel (7850 kg/m^3): 1.41 kg/m (a stranded St 180 messenger)
      EI_Nm2: 100             # N m^2 [assumed] a stranded wire bends easily; the messenger's EI has little influence
    - name: auxiliary
      role: auxiliary
      tension_N: 14700        # N    [assumed] see the messenger
      mass_kg_m: 1.33         # kg/m [assumed] 150 mm^2 of copper (8890 kg/m^3): 1.33 kg/m
      EI_Nm2: 50              # N m^2 [assumed] a stranded wire: little bending stiffness
      height_m: 0.15          # m    [assumed] the auxiliary's designed height above the contact wire (hangers ~ 0.15 m)
      hangers:
        stiffness_N_m: 100000 # N/m  [assumed] as the EN 50318 reference dropper
        mass_kg_m: 0.1        # kg/m [assumed] a light hanger
        clamp_lower_kg: 0.15  # kg   [assumed] as the Melton contact-wire clamp (models/melton_like.yaml)
        clamp_upper_kg: 0.1   # kg   [assumed] a small clamp on the auxiliary
    - name: contact
      role: contact
      tension_N: 14700        # N    [assumed] see the messenger
      mass_kg_m: 1.5          # kg/m [assumed] 170 mm^2 of copper (8890 kg/m^3): 1.51 kg/m
      youngs_modulus_Pa: 1.2e11   # Pa [assumed] a copper contact wire
      area_m2: 1.7e-4         # m^2  [assumed] 170 mm^2; EI = E A^2 / (4 pi) = 276 N m^2 (solid round section)
  droppers:                   # span droppers: messenger to auxiliary
    stiffness_N_m: 100000     # N/m  [assumed] as the EN 50318 reference dropper
    mass_kg_m: 0.1            # kg/m [assumed]
    clamp_contact_kg: 0.15    # kg   [assumed] its lower clamp (on the auxiliary)
    clamp_messenger_kg: 0.15  # kg   [assumed] its upper clamp (on the messenger)
  steady_arm:
    mass_kg: 1.0              # kg   [assumed] the EN 50318 reference value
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
    contact_stiffness_N_m: 50000    # N/m
    offset_m: 0                     # m

simulation:
  speed_kmh: 240              # km/h [assumed] 67 % of the contact wire's wave speed (99 m/s, 357 km/h)
  start_x_m: 0                # m    [assumed]
  sample_hz: 1000             # Hz   [assumed]
  window_m: [200, 300]        # m    [assumed] spans 5 and 6
  filter: fft                 #      [assumed] EN 50318's 20 Hz low pass
  cutoff_hz: 20               # Hz   [assumed]
  element_max_m: 0.25         # m    [assumed] numerical choice of olesim
  rtol: 1.0e-5                # -    [assumed] numerical choice of olesim
  atol_m: 1.0e-7              # m    [assumed] numerical choice of olesim
  integrator: ida             #      [assumed] numerical choice of olesim
  newmark_dt_s: 1.0e-3        # s    [assumed] numerical choice of olesim
  hht_alpha: 0                # -    [assumed] numerical choice of olesim
