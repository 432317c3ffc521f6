# EN 50318:2002 reference case at 300 km/h: bands from docs/en50318-2002.md
# ("Acceptance bands").  The model file is the same for both speeds; nothing is tuned per speed.
name: en50318-2002-300
model: ../../models/en50318_2002.yaml
speed_kmh: 300
bands:
  mean_N: [110, 120]
  std_N: [32, 40]
  stat_max_N: [210, 230]
  stat_min_N: [-5, 20]
  max_N: [190, 225]
  min_N: [30, 55]
  uplift_max_mm: [55, 65]
  loss_pct: [0, 0]
