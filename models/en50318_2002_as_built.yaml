# en50318_2002_as_built.yaml: the EN 50318:2002 reference catenary and pantograph
# (models/en50318_2002.yaml, every number and its provenance as there) as a line is
# built: a random contact-wire height-error profile and Gaussian construction
# errors (catenary.random_geometry, docs/model-file.md).  `olesim montecarlo` runs
# samples of it (seed S + i); `run --ideal` is the reference line itself.  The
# random inputs are [assumed] values of a line within usual installation
# tolerances, not measurements: replace them by a measured PSD (psd.table_file)
# and the tolerances of the line studied.
#
# Where the numbers come from: docs/en50318-2002.md.  The standard's
# own text was not at hand when this file was written.
#   [spec]    stated in Beagles et al., "Validation of a new model for railway
#             overhead line dynamics", Proc. ICE Transport 169(5), 2016, which
#             quotes the standard, or confirmed by more than one secondary source.
#   [assumed] reproduced from the secondary literature, or a modelling
#             assumption of this project; the quoted spec text says which.
# Beside every number: its unit (also in the key name) and its provenance, with
# the words of the spec file in quotes.  SI units throughout.
# Stagger (+-0.2 m [spec]) is ignored: the model is 2-D, in the vertical plane.

name: en50318-2002

catenary:
  encumbrance_m: 1.2          # m   [spec] "encumbrance (messenger above contact wire at the masts) | 1.2 m"
  mast_height_m: 6.5          # m   [assumed] not in the spec; only height differences matter, so the value is arbitrary
  spans:
    - repeat: 10              # -   [spec] "spans | 10 x 60 m, masts at 0, 60, ..., 600 m"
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
                              #      (schema: or axial_stiffness_N, EA in N, instead of stiffness_N_m: each
                              #      dropper then gets k = EA / its own unstretched length; models/benchmark2015_like.yaml)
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
  # irregularities:           # (schema, none here) contact-wire height errors along the line, a table:
  #   x_m: [250, 270, 290]    # m   absolute positions, strictly increasing, on the line, at least 2 points
  #   height_mm: [0, 20, 0]   # mm  error, up +: linearly interpolated between the points, 0 outside the table
  #   Reading implemented: the error is geometry built into the static design.  The designed contact-wire
  #   height at every dropper, steady arm and wire end gets the error added, so the computed dropper lengths
  #   follow and the static equilibrium carries it; the contact law's static height term (src/system/system.c,
  #   ole_system_contact) reads that static solution, so the pantograph sees it.  Between droppers the wire
  #   takes its own static shape: an error shorter than the dropper spacing is seen only at the droppers.
  #   From the command line: --set 'catenary.irregularities={x_m: [250, 270, 290], height_mm: [0, 20, 0]}'
  # wire ends: "both wires vertically fixed" [assumed] (built into the model, no key)
  random_geometry:
    seed: 1                   # -      the realization; montecarlo sets it per sample
    psd:                      # [assumed] the rational form of the track-irregularity spectra, scaled so that the
                              # profile's sigma over the band is 5 mm: a contact wire held within about +-10 mm (2 sigma)
                              # of its design height, as installation tolerances allow
      A_m_rad: 1.8166e-6      # m rad  [assumed] gives sigma = 5.0 mm over [1, 120] m with the two below
      omega_r_rad_m: 0.05     # rad/m  [assumed] the spectrum flattens beyond 125 m wavelength
      omega_c_rad_m: 1.0      # rad/m  [assumed] and falls as lambda^4 below 6.3 m
    wavelength_m: [1.0, 120.0]  # m    [assumed] from 1 m (Song et al. 2021: down to 1/16 of the dropper interval,
                              #        here 6.5 m / 16 = 0.4 m; 1 m keeps 4 elements of 0.25 m per wave) to two spans
    apply: construction       # -      [assumed] the droppers made for the ideal profile, the line installed with the error
    dropper_length_sd_mm: 3.0 # mm     [assumed] a dropper cut and crimped within about +-5 mm
    support_height_sd_mm: 10.0  # mm   [assumed] a mast's supports set within about +-20 mm
    dropper_position_sd_m: 0.05 # m    [assumed] a dropper clamped within about +-0.1 m of its place

pantographs:
  - masses_kg: [7.2, 15.0]          # kg    [assumed] "head mass m1 (in contact with the wire) | 7.2 kg", "frame mass m2 | 15 kg" (literature reproduction of the standard's table)
    stiffness_N_m: [4200, 50]       # N/m   [assumed] "head suspension k1 ... (head to frame) | 4200 N/m", "frame suspension k2 ... (frame to the fixed base) | 50 N/m"
    damping_Ns_m: [10, 90]          # N s/m [assumed] "c1 ... 10 N s/m", "c2 ... 90 N s/m"
    static_force_N: 120             # N     [spec] "static uplift force | 120 N, constant, applied to the frame"
    static_force_mass: 1            # -     [spec] "applied to the frame" (mass index 1)
    aero_coeff_Ns2_m2: 0            # N s^2/m^2 [spec] "aerodynamic force | none"
    contact_stiffness_N_m: 50000    # N/m   [spec] "penalty spring 50 kN/m acting in compression only"
    offset_m: 0                     # m     [spec] a single pantograph

simulation:
  speed_kmh: 250              # km/h [spec] "250 and 300 km/h"; the validation cases override it
  start_x_m: 0                # m    [spec] "base | moves at constant speed and constant height, starting at x = 0"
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
  newmark_dt_s: 1.0e-3        # s    [assumed] numerical choice of olesim (--integrator newmark step), not in the spec;
                              #      measured: within 0.6 N of the converged answer at 300 km/h, 0.5 ms within 0.2 N
                              #      (README, Performance)
  hht_alpha: 0                # -    [assumed] numerical choice of olesim: average acceleration (no numerical damping)

# fatigue: inputs of the contact wire's stress and of fatigue damage (issue 13); optional. The
# standard says nothing about them: every number here is [assumed]. No S-N curve is given
# (dropper_sn, contact_wire_sn): without a source for one, damage is left out (null).
fatigue:
  contact_wire:               # section for sigma = T/A + E c w'' at the bottom fibre
    area_m2: 1.5e-4           # m^2  [assumed] 1.35 kg/m / 8890 kg/m^3 (copper) = 152 mm^2: the standard size 150 mm^2 (EN 50149 AC-150)
    fibre_m: 6.91e-3          # m    [assumed] radius of a round section of 150 mm^2, sqrt(A / pi); a grooved wire's differs
    youngs_modulus_Pa: 1.17e11 # Pa  [assumed] copper contact wire, E = 117 GPa: the Melton test-track contact wire (models/melton_like.yaml source)
  messenger_wire:             # section for its stress at the supports (a stranded wire: a nominal bottom-fibre figure)
    area_m2: 1.2e-4           # m^2  [assumed] 1.07 kg/m / 8900 kg/m^3 (bronze) = 120 mm^2: the standard size Bz II 120
    fibre_m: 6.18e-3          # m    [assumed] radius of a round section of 120 mm^2, sqrt(A / pi)
    youngs_modulus_Pa: 1.0e11 # Pa   [assumed] bronze messenger, E = 100 GPa: the Melton test-track messenger (models/melton_like.yaml source)
