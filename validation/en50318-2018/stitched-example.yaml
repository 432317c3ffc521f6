# stitched-example.yaml: how to validate a stitched catenary against EN 50318:2018, whose
# reference models include a stitched AC catenary.  The standard's reference data and its
# acceptance bands are not public, so this file does NOT hold them: the model is the System 25
# imitation (models/stitched_system25_like.yaml) and every band below is an EXAMPLE, wide
# enough to show the mechanism (a run inside them passes), not a standard's value.
#
# A user who holds EN 50318:2018: point `model` at a model file of the standard's stitched
# reference catenary and pantograph (catenary.wires with role: stitch; docs/model-file.md), set
# `speed_kmh` to each speed the standard gives (one case file per speed), and replace every band
# with the standard's.  Then: olesim validate validation/en50318-2018/CASE.yaml
name: en50318-2018-stitched-example
model: ../../models/stitched_system25_like.yaml
speed_kmh: 250
bands:                        # EXAMPLE values, not the standard's (see the header)
  mean_N: [100, 130]          # N   EXAMPLE
  std_N: [15, 40]             # N   EXAMPLE
  stat_max_N: [150, 250]      # N   EXAMPLE
  stat_min_N: [0, 80]         # N   EXAMPLE
  max_N: [150, 250]           # N   EXAMPLE
  min_N: [30, 90]             # N   EXAMPLE
  uplift_max_mm: [40, 120]    # mm  EXAMPLE
  loss_pct: [0, 0]            # %   EXAMPLE
