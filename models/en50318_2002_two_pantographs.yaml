# en50318_2002_two_pantographs.yaml: the EN 50318:2002 reference catenary and
# pantograph (models/en50318_2002.yaml, whose comments give every number's
# source) with a second, identical pantograph 200 m behind the first, at
# 300 km/h: the trailing pantograph runs on a line already set moving by the
# leading one (docs/real-lines.md: "several pantographs on one train at given
# spacings (... typical spacings 8-200 m)").  Both get their statistics over
# the same window, 240-360 m, each by its own contact point.
#
# Changes from the reference, each [assumed] for this variant:
#  - pantographs[1]: a copy of pantograph 0 with offset_m: 200.
#  - the line is extended from 10 to 14 spans (840 m) and the run ends when
#    the leading pantograph reaches 600 m (simulation.end_x_m), so the trailing
#    one (at -200 m when the leader starts at 0) crosses the whole window
#    (up to 400 m), while the leader stays 240 m or more from the anchored end
#    of the line: on the 600 m reference line the leader would be within 40 m
#    of the end while the trailing one crosses the window.
#  - speed_kmh: 300 (the reference file says 250; its validation runs 250 and 300).
# Off the line (x < 0) the contact wire is rigid and level (src/system/system.c).
#
# Where the numbers come from: as in models/en50318_2002.yaml:
#   [spec]    stated in Beagles et al., Proc. ICE Transport 169(5), 2016, quoting
#             EN 50318:2002 (docs/en50318-2002.md).
#   [assumed] reproduced from the secondary literature, or a modelling choice.
# SI units throughout.

name: en50318-2002-two-pantographs

catenary:
  encumbrance_m: 1.2          # m   [spec] "encumbrance (messenger above contact wire at the masts) | 1.2 m"
  mast_height_m: 6.5          # m   [assumed] not in the spec; only height differences matter, so the value is arbitrary
  spans:
    - repeat: 14              # -   [assumed] 14 x 60 m (the reference: 10 x 60 m), see the header
      length_m: 60.0          # m   [spec] "10 x 60 m"
      # m from the span's first mast  [spec] "9, at 5, 10.5, 17, 23.5, 30, 36.5, 43, 49.5, 55 m from the span's first mast"
      droppers_m: [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]
      # mm  [assumed] "no pre-sag: level at every dropper point and at the steady arms"
      presag_mm: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  contact_wire:
    tension_N: 20000          # N    [spec] "contact wire | tension 20 kN, 1.35 kg/m"
    mass_kg_m: 1.35           # kg/m [spec] "1.35 kg/m"
    EI_Nm2: 195               # N m^2 [assumed] "contact wire bending stiffness EI | 195 N m^2"
  messenger_wire:
    tension_N: 16000          # N    [spec] "messenger wire | tension 16 kN, 1.07 kg/m"
    mass_kg_m: 1.07           # kg/m [spec] "1.07 kg/m"
    EI_Nm2: 100               # N m^2 [assumed] "messenger bending stiffness EI | 100 N m^2 (little influence)"
  droppers:
    stiffness_N_m: 100000     # N/m  [spec] "dropper stiffness | 100 kN/m in tension, 0 in compression (slack)"
    mass_kg_m: 0              # kg/m [spec] "dropper and clamp mass | 0"
    clamp_contact_kg: 0       # kg   [spec] "dropper and clamp mass | 0"
    clamp_messenger_kg: 0     # kg   [spec] "dropper and clamp mass | 0"
  steady_arm:
    mass_kg: 1.0              # kg   [assumed] "1 kg point mass on the contact wire at each inner mast"
    stiffness_N_m: 0          # N/m  [assumed] "no vertical stiffness; statically it holds the wire level"
  messenger_support:
    type: fixed               #      [assumed] "messenger support | vertically fixed at every mast"
  damping:                    #      [assumed] "Rayleigh, C = 0.0125 s^-1 M + 1e-4 s K (values used for the 2015 international benchmark catenary)"
    alpha_1_s: 0.0125         # 1/s  [assumed] "0.0125 s^-1"
    beta_s: 1.0e-4            # s    [assumed] "1e-4 s"
  gravity_m_s2: 9.81          # m/s^2 [assumed] standard gravity; not in the spec
  # wire ends: "both wires vertically fixed" [assumed] (built into the model, no key)

pantographs:
  - masses_kg: [7.2, 15.0]          # kg    [assumed] "head mass m1 (in contact with the wire) | 7.2 kg", "frame mass m2 | 15 kg" (literature reproduction of the standard's table)
    stiffness_N_m: [4200, 50]       # N/m   [assumed] "head suspension k1 ... (head to frame) | 4200 N/m", "frame suspension k2 ... (frame to the fixed base) | 50 N/m"
    damping_Ns_m: [10, 90]          # N s/m [assumed] "c1 ... 10 N s/m", "c2 ... 90 N s/m"
    static_force_N: 120             # N     [spec] "static uplift force | 120 N, constant, applied to the frame"
    static_force_mass: 1            # -     [spec] "applied to the frame" (mass index 1)
    aero_coeff_Ns2_m2: 0            # N s^2/m^2 [spec] "aerodynamic force | none"
    contact_stiffness_N_m: 50000    # N/m   [spec] "penalty spring 50 kN/m acting in compression only"
    offset_m: 0                     # m     leading pantograph
  - masses_kg: [7.2, 15.0]          # kg    [assumed] "head mass m1 (in contact with the wire) | 7.2 kg", "frame mass m2 | 15 kg" (literature reproduction of the standard's table)
    stiffness_N_m: [4200, 50]       # N/m   [assumed] "head suspension k1 ... (head to frame) | 4200 N/m", "frame suspension k2 ... (frame to the fixed base) | 50 N/m"
    damping_Ns_m: [10, 90]          # N s/m [assumed] "c1 ... 10 N s/m", "c2 ... 90 N s/m"
    static_force_N: 120             # N     [spec] "static uplift force | 120 N, constant, applied to the frame"
    static_force_mass: 1            # -     [spec] "applied to the frame" (mass index 1)
    aero_coeff_Ns2_m2: 0            # N s^2/m^2 [spec] "aerodynamic force | none"
    contact_stiffness_N_m: 50000    # N/m   [spec] "penalty spring 50 kN/m acting in compression only"
    offset_m: 200                   # m     [assumed] trailing pantograph 200 m behind (docs/real-lines.md "typical spacings 8-200 m")

simulation:
  speed_kmh: 300              # km/h [spec] "250 and 300 km/h": 300 here
  start_x_m: 0                # m    [spec] "base | moves at constant speed and constant height, starting at x = 0"
  end_x_m: 600                # m    [assumed] the leader stops at 600 m, the trailing pantograph at 400 m (header)
  sample_hz: 1000             # Hz   [spec] "output sampling | fixed rate, 1 kHz by default"
  window_m: [240, 360]        # m    [spec] "analysis window | contact point between x = 240 m and x = 360 m (spans 5 and 6)"
  filter: fft                 #      [spec] "Default: FFT of the whole record, components above 20 Hz removed, inverse FFT"
  cutoff_hz: 20               # Hz   [spec] "contact force low-pass filtered at 20 Hz, zero phase"
  element_max_m: 0.25         # m    [assumed] numerical choice of olesim (finite-element length), not in the spec;
                              #      measured: 0.25 -> 0.125 m moves no statistic by more than 0.5 N (README, convergence)
  rtol: 1.0e-5                # -    [assumed] numerical choice of olesim (integrator relative tolerance), not in the spec;
                              #      measured: statistics within 0.1 N of the rtol 1e-6 answer (README, convergence)
  atol_m: 1.0e-7              # m    [assumed] numerical choice of olesim (integrator absolute tolerance), not in the spec
  integrator: ida             #      [assumed] numerical choice of olesim, not in the spec
