# melton-synthetic.yaml: EN 50318 second stage, validation against measurements on a line, shown
# on a SYNTHETIC record (record.csv, made by make-record.sh: olesim's own output of a different model,
# with noise; not a measurement).  Written by make-record.sh; rerun it to regenerate both files.
name: melton-synthetic
model: ../../models/melton_like.yaml    # the model validated, relative to this file
speed_kmh: 185                          # km/h [spec] the Melton run's speed
set: ["simulation.integrator=newmark"]  # [assumed] IDA stops on this model at t = 2.1 s (root finding), Newmark runs
filter: {kind: fft, cutoff_hz: 20}      # EN 50318's 20 Hz low pass, for model and record alike
measured:
  file: record.csv                      # relative to this file
  columns: {x_m: distance_m, t_s: time_s, force_N: F_contact_N, height_m: head_height_mm}
  scale: {height_m: 0.001}              # the logger writes mm
  offset_m: 0                           # the +1.2 m odometry offset is left for the alignment to find
  search_m: 5                           # m: best shift searched within +- 5 m
  uplift_max_mm: {243: 33.2, 301: 31.9, 356: 32.8, 406: 36.3, 452: 36.9}   # mm at the supports (m), synthetic
tolerance_pct: 20                       # % EN 50318:2002, second stage
