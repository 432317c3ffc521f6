# random.yaml: tests/cli/small.yaml's two spans as built: a random height-error profile and
# dropper-length errors (tests/random.sh, tests/scheduler.sh).  Every parameter is a test value.
name: cli-random
catenary:
  encumbrance_m: 1.2
  mast_height_m: 6.5
  spans:
    - repeat: 2
      length_m: 60.0
      droppers_m: [5.0, 17.0, 30.0, 43.0, 55.0]
      presag_mm: [0, 0, 0, 0, 0]
  contact_wire: { tension_N: 20000, mass_kg_m: 1.35, EI_Nm2: 195 }
  messenger_wire: { tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100 }
  droppers: { stiffness_N_m: 100000 }
  steady_arm: { mass_kg: 1.0 }
  damping: { alpha_1_s: 0.0125, beta_s: 1.0e-4 }
  random_geometry:
    seed: 5
    psd: { A_m_rad: 4.0e-7, omega_r_rad_m: 0.05, omega_c_rad_m: 1.0 }
    wavelength_m: [1.0, 60.0]
    dropper_length_sd_mm: 3
pantographs:
  - masses_kg: [7.2, 15.0]
    stiffness_N_m: [4200, 50]
    damping_Ns_m: [10, 90]
    static_force_N: 120
    static_force_mass: 1
    contact_stiffness_N_m: 50000
simulation:
  speed_kmh: 250
  window_m: [20, 100]
  integrator: newmark
