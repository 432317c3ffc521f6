# melton_like.yaml: a 675 m plain-line section imitating the Melton test-track
# (UK) case of a published validation (Beagles et al., "Validation of a new
# model for railway overhead line dynamics", Proc. ICE Transport 169(5), 2016):
# 12 spans of 46-65 m, 4 or 5 droppers per span, a Class 395 train at 185 km/h,
# a three-mass pantograph with an aerodynamic force, statistics over spans 5-8.
# It is NOT the published section: only its inputs are known (list in
# docs/real-lines.md, "A known real section to imitate"), so this file
# picks plausible span lengths and dropper positions and says so.
#
# Where the numbers come from:
#   [spec]    stated in docs/real-lines.md (the paper's inputs), quoted.
#   [assumed] picked for this file (the paper did not publish it), said why.
# SI units throughout.  2-D model: stagger ignored.
#
# Geometry [assumed]: the span lengths 55, 60, 65, 63, 58, 55, 50, 46, 52, 60,
# 65, 46 m (sum 675 m, the section's length) mix the published range; spans of
# 55 m and more get 5 droppers, shorter ones 4, the first and last 4.5 m from
# the masts and the others evenly between.  Level masts, no pre-sag.
#
# Damping: beta as printed, 0.011 s, looks suspicious (a misprint of 1.1e-4?):
# stiffness-proportional damping gives zeta = beta w / 2, i.e. zeta = 0.17 at
# 5 Hz and 0.69 at 20 Hz, so it nearly removes the 5-20 Hz content the EN 50318
# statistics are about.  The run is offered with the printed value; compare
#   olesim run models/melton_like.yaml --set catenary.damping.beta_s=1.1e-4

name: melton-like

catenary:
  encumbrance_m: 1.2          # m    [assumed] not published; the EN 50318 reference value
  mast_height_m: 6.5          # m    [assumed] not published; level masts (only differences matter)
  spans:                      # m    [spec] "12 spans of 46-65 m, 4 or 5 droppers per span"; lengths and positions [assumed], see above
    - {length_m: 55, droppers_m: [4.5, 16.0, 27.5, 39.0, 50.5]}          # span 1,  mast at 0 m
    - {length_m: 60, droppers_m: [4.5, 17.25, 30.0, 42.75, 55.5]}        # span 2,  55 m
    - {length_m: 65, droppers_m: [4.5, 18.5, 32.5, 46.5, 60.5]}          # span 3,  115 m
    - {length_m: 63, droppers_m: [4.5, 18.0, 31.5, 45.0, 58.5]}          # span 4,  180 m
    - {length_m: 58, droppers_m: [4.5, 16.75, 29.0, 41.25, 53.5]}        # span 5,  243 m (window starts)
    - {length_m: 55, droppers_m: [4.5, 16.0, 27.5, 39.0, 50.5]}          # span 6,  301 m
    - {length_m: 50, droppers_m: [4.5, 18.17, 31.83, 45.5]}              # span 7,  356 m
    - {length_m: 46, droppers_m: [4.5, 16.83, 29.17, 41.5]}              # span 8,  406 m (window ends at 452 m)
    - {length_m: 52, droppers_m: [4.5, 18.83, 33.17, 47.5]}              # span 9,  452 m
    - {length_m: 60, droppers_m: [4.5, 17.25, 30.0, 42.75, 55.5]}        # span 10, 504 m
    - {length_m: 65, droppers_m: [4.5, 18.5, 32.5, 46.5, 60.5]}          # span 11, 564 m
    - {length_m: 46, droppers_m: [4.5, 16.83, 29.17, 41.5]}              # span 12, 629 m, last mast at 675 m
  contact_wire:
    tension_N: 16500          # N    [spec] "contact wire 120 mm^2, 16.5 kN"
    mass_kg_m: 1.07           # kg/m [spec] "1.07 kg/m"
    youngs_modulus_Pa: 1.17e11   # Pa [spec] "E = 117 GPa"
    area_m2: 1.2e-4           # m^2  [spec] "120 mm^2"; EI = E A^2 / (4 pi) = 134 N m^2 (solid round section [assumed]:
                              #      a grooved contact wire is close to it)
  messenger_wire:
    tension_N: 13000          # N    [spec] "messenger (catenary wire) 65 mm^2, 13 kN"
    mass_kg_m: 0.6            # kg/m [spec] "0.6 kg/m"
    youngs_modulus_Pa: 1.0e11 # Pa   [spec] "E = 100 GPa"
    area_m2: 6.5e-5           # m^2  [spec] "65 mm^2"; EI = 33.6 N m^2 as a solid section [assumed]: a stranded wire is
                              #      much less stiff in bending, and the messenger's EI has little influence
  droppers:
    stiffness_N_m: 1260000    # N/m  [spec] "droppers 1260 kN/m in tension"
    mass_kg_m: 0.093          # kg/m [spec] "0.093 kg/m"
    clamp_contact_kg: 0.15    # kg   [spec] "contact-wire clamp 0.15 kg"
    clamp_messenger_kg: 0.15  # kg   [spec] "messenger clamp 0.15 kg"
  steady_arm:
    mass_kg: 0.924            # kg   [spec] "registration arm 0.924 kg"
    stiffness_N_m: 0          # N/m  [assumed] not published: no vertical stiffness
  messenger_support:
    type: fixed               #      [assumed] not published: vertically fixed at every mast
  damping:
    alpha_1_s: 0.0055         # 1/s  [spec] "Rayleigh damping alpha = 0.0055 s^-1"
    beta_s: 0.011             # s    [spec] "(beta as printed: 0.011 s)"; suspicious, see the header
  gravity_m_s2: 9.81          # m/s^2 [assumed] standard gravity
  # wire ends: both wires vertically fixed at the first and last mast [assumed] (built into the model)

pantographs:
  # [spec] "3-mass pantograph"; the Class 395's pantograph data were not published, so the masses,
  # springs and dampers are [assumed]: the three-mass set often quoted in the literature for a
  # high-speed pantograph (the "DSA 380" model of Chinese studies, e.g. Zhou and Zhang, Vehicle System
  # Dynamics 49, 2011), reproduced from secondary material, unconfirmed.  Order: head first.
  - masses_kg: [7.12, 6.0, 5.8]         # kg    [assumed] head, upper frame, lower frame
    stiffness_N_m: [9430, 14100, 0.1]   # N/m   [assumed] head-upper frame, upper-lower frame, lower frame-base
    damping_Ns_m: [0, 0, 70]            # N s/m [assumed] same placement
    static_force_N: 70                  # N     [assumed] not published: a usual UK static uplift; with the aerodynamic
                                        #       force the mean is 104 N at 185 km/h, EN 50367's AC target 0.00097 v^2 + 70 = 103 N
    static_force_mass: 2                # -     [assumed] on the lower frame (mass index 2)
    aero_coeff_Ns2_m2: 0.01301          # N s^2/m^2 [spec] "aerodynamic force 0.01301 N s^2/m^2 v^2" (v in m/s: 34.4 N at 185 km/h)
    aero_mass: 2                        # -     [assumed] on the lower frame, with the static force
    contact_stiffness_N_m: 50000        # N/m   [spec] "contact spring 50 kN/m"
    offset_m: 0                         # m     [spec] one pantograph

simulation:
  speed_kmh: 185              # km/h [spec] "run at 185 km/h by a Class 395 train"
  start_x_m: 0                # m    [assumed] from the first mast
  sample_hz: 1000             # Hz   [assumed] olesim's default output rate
  window_m: [243, 452]        # m    [spec] "statistics over spans 5-8" (masts 5 to 9 of the picked geometry)
  filter: fft                 #      [assumed] EN 50318's 20 Hz low pass, as the reference case
  cutoff_hz: 20               # Hz   [assumed] as the reference case
  element_max_m: 0.25         # m    [assumed] numerical choice of olesim, as the reference model
  rtol: 1.0e-5                # -    [assumed] numerical choice of olesim
  atol_m: 1.0e-7              # m    [assumed] numerical choice of olesim
  integrator: ida             #      [assumed] numerical choice of olesim
