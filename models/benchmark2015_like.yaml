# benchmark2015_like.yaml: a catenary like the one of the 2015 international
# pantograph-catenary interaction benchmark (Bruni et al., "The results of the
# pantograph-catenary interaction benchmark", Vehicle System Dynamics 53(3),
# 2015): uniform 55 m spans with 9 droppers, a designed contact-wire pre-sag,
# messenger supports and steady arms on springs, droppers given by EA, and a
# three-mass pantograph.  The inputs are those reproduced in public material
# (docs/real-lines.md, "The 2015 international benchmark catenary",
# marked there as unconfirmed); everything else is [assumed] and said why.
# "-like": not a reproduction of the benchmark's results.
#
# Where the numbers come from:
#   [spec]    stated in docs/real-lines.md, quoted.
#   [assumed] picked for this file, said why.
# SI units throughout.  2-D model: stagger ignored.
#
# Droppers: the input is one axial stiffness EA = 200 kN for all droppers, so
# the schema's `axial_stiffness_N` is used: each dropper's stiffness is
# EA / L0 with L0 its own unstretched length, computed by the static design
# (here 0.75-1.03 m, so 195-267 kN/m), instead of one stiffness for all.

name: benchmark2015-like

catenary:
  encumbrance_m: 1.2          # m    [spec] "encumbrance 1.2 m"
  mast_height_m: 6.5          # m    [assumed] arbitrary (level masts: only differences matter)
  spans:
    - repeat: 10              # -    [assumed] number of spans: 10, the analysis window the middle two
      length_m: 55.0          # m    [spec] "55 m spans"
      # m from the span's first mast [spec] "at 4.5, 10.25, 16.0, 21.75, 27.5, 33.25, 39.0, 44.75, 50.5 m"
      droppers_m: [4.5, 10.25, 16.0, 21.75, 27.5, 33.25, 39.0, 44.75, 50.5]
      # mm [spec] "contact-wire pre-sag 0, 24, 41, 52, 55, 52, 41, 24, 0 mm at those droppers"
      presag_mm: [0, 24, 41, 52, 55, 52, 41, 24, 0]
  contact_wire:
    tension_N: 22000          # N     [spec] "contact wire 22 kN, 1.35 kg/m, EI 195 N m^2"
    mass_kg_m: 1.35           # kg/m  [spec] "1.35 kg/m"
    EI_Nm2: 195               # N m^2 [spec] "EI 195 N m^2"
  messenger_wire:
    tension_N: 16000          # N     [spec] "messenger 16 kN, 1.08 kg/m, EI 131.7 N m^2"
    mass_kg_m: 1.08           # kg/m  [spec] "1.08 kg/m"
    EI_Nm2: 131.7             # N m^2 [spec] "EI 131.7 N m^2"
  droppers:
    axial_stiffness_N: 200000 # N     [spec] "droppers EA 200 kN"; each dropper k = EA / its length (header)
    mass_kg_m: 0.117          # kg/m  [spec] "0.117 kg/m"
    clamp_contact_kg: 0.165   # kg    [spec] "clamps 0.165 kg (contact wire side)"
    clamp_messenger_kg: 0.195 # kg    [spec] "and 0.195 kg (messenger side)"
  steady_arm:
    mass_kg: 1.0              # kg    [assumed] not in the spec: the EN 50318 reference's 1 kg
    stiffness_N_m: 2673.58    # N/m   [spec] "steady-arm spring 2673.58 N/m"
  messenger_support:
    type: spring              #       [spec] "messenger support spring 500 kN/m"
    stiffness_N_m: 500000     # N/m   [spec] "500 kN/m"
  damping:                    #       [assumed] Rayleigh C = 0.0125 s^-1 M + 1e-4 s K: the values quoted for the
    alpha_1_s: 0.0125         # 1/s   2015 benchmark in docs/en50318-2002.md (see models/en50318_2002.yaml)
    beta_s: 1.0e-4            # s
  gravity_m_s2: 9.81          # m/s^2 [assumed] standard gravity
  # wire ends: both wires vertically fixed at the first and last mast [assumed] (built into the model)

pantographs:
  # [spec] "three-mass pantograph 6.0 / 9.0 / 7.5 kg with springs 160 / 15500 / 7000 N/m (damping not
  # reproduced)".  Read from the base up [assumed]: 6.0 kg lower mass on 160 N/m to the base (a head
  # suspension of 160 N/m would be far too soft), 9.0 kg on 15500 N/m to it, the 7.5 kg head on 7000 N/m.
  # The schema lists the head first, so the lists below are reversed.
  - masses_kg: [7.5, 9.0, 6.0]          # kg    [spec] head, upper, lower mass (reversed order, see above)
    stiffness_N_m: [7000, 15500, 160]   # N/m   [spec] head-upper, upper-lower, lower-base (reversed order)
    damping_Ns_m: [0, 0, 100]           # N s/m [assumed] "damping not reproduced": 100 N s/m from the lowest mass to
                                        #       the base and none elsewhere, as recalled from secondary material
    static_force_N: 169               # N     [assumed] not in the spec: EN 50367's AC target mean 0.00097 v^2 + 70 at 320 km/h
    static_force_mass: 2                # -     [assumed] on the lowest mass
    aero_coeff_Ns2_m2: 0                # N s^2/m^2 [assumed] none: the constant force stands for the aerodynamic part
    contact_stiffness_N_m: 50000        # N/m   [assumed] the EN 50318 reference's penalty spring
    offset_m: 0                         # m     [assumed] one pantograph

simulation:
  speed_kmh: 320              # km/h [assumed] the benchmark's speed as recalled (70 % of the contact wire's wave speed, 460 km/h)
  start_x_m: 0                # m    [assumed] from the first mast
  sample_hz: 1000             # Hz   [assumed] olesim's default output rate
  window_m: [220, 330]        # m    [assumed] the middle two spans, 5 and 6
  filter: fft                 #      [assumed] EN 50318's 20 Hz low pass
  cutoff_hz: 20               # Hz   [assumed]
  element_max_m: 0.25         # m    [assumed] numerical choice of olesim, as the reference model
  rtol: 1.0e-5                # -    [assumed] numerical choice of olesim
  atol_m: 1.0e-7              # m    [assumed] numerical choice of olesim
  integrator: ida             #      [assumed] numerical choice of olesim
