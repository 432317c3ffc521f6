# EN 50318:2002 reference case at 250 km/h: bands from docs/en50318-2002.md
# ("Acceptance bands").  The model file is the same for both speeds; nothing is tuned per speed.
name: en50318-2002-250
model: ../../models/en50318_2002.yaml
speed_kmh: 250
bands:
  mean_N: [110, 120]
  std_N: [26, 31]
  stat_max_N: [190, 210]
  stat_min_N: [20, 40]
  max_N: [175, 210]
  min_N: [50, 75]
  uplift_max_mm: [48, 55]
  loss_pct: [0, 0]
