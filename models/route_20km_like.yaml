# route_20km_like.yaml: an IMITATION of a mainline route, NOT a real line: 18 tension sections
# of 20-25 spans (1.0-1.5 km each) joined by 3-span overlaps, 20728 m in all, with one
# neutral section; the catenary of models/melton_like.yaml (the Melton test track's published
# wires, droppers and registration arms, [spec] there) at 200 km/h, one or two pantographs.
# Its purpose: a real-sized route for the route integrator (issue 14) and its plots.
#
# Where the numbers come from:
#   [spec]    stated in docs/real-lines.md for the Melton case (via models/melton_like.yaml).
#   [assumed] picked for this imitation, said why.  Nothing here was measured on a line.
#
# Sections (models/route/s01.yaml ... s18.yaml, each a catenary: block with its own
# comments): span counts [22, 24, 21, 23, 25, 20, 24, 22, 23, 21, 25, 22, 20, 24, 23, 21, 22, 24] [assumed]: tension sections of
# 20-25 spans and 1.0-1.5 km, as usual on mainlines (balance weights at both ends).  Span
# lengths [assumed]: the route's masts are spaced by the repeating sequence [60, 63, 57, 65, 54, 61, 50, 58, 64, 55, 62, 52, 59, 56, 65, 53] m (mixed
# 50-65 m, mean 58.38 m); each section takes its spans in order, sharing 3 with the previous.
# Droppers [assumed]: 4 in spans up to 52 m, 5 up to 60 m, 6 beyond, the first and last 4.5 m
# from the masts (as models/melton_like.yaml), evenly between.  Level masts, no pre-sag.
#
# Overlap geometry [assumed] (2-D: the wires' lateral offset is ignored).  Running height
# h = 6.5 - 1.2 = 5.3 m.  At the overlap's four masts A, B, C, D the leaving section's contact
# wire is at h, h, h + 0.2 m and h + 0.5 m (D: its end anchor), the arriving one's mirrors it:
# h + 0.5 m (A: its anchor), h + 0.2 m, h, h.  So in the middle span B-C the two wires cross at
# the same height (h + 0.1 m) in mid-span, the usual arrangement of a 3-span overlap: before the
# crossing the pantograph runs on the leaving wire, after it on the arriving one, and near it on
# both.  0.2 m over a 50-65 m span is a gradient of 3-4 per mille, steeper than a 200 km/h
# design would choose: kept from the test route (models/route_3sections.yaml) for clarity.
#
# Neutral section [assumed]: in S09, in mid-span of its span 12 (route chainage about
# 9840 m): two section insulators 6 m apart on the contact wire, 12 kg each, each held by a
# vertical spring of 2000 N/m (catenary.masses[] with stiffness_N_m): plausible figures for an
# insulator assembly, not a product's data.
#
# `olesim check models/route_20km_like.yaml` prints the sections' chainage, the route's length
# and every mast.

name: route-20km-like

route:
  sections:
    - name: S01
      include: route/s01.yaml
    - name: S02
      include: route/s02.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S01
    - name: S03
      include: route/s03.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S02
    - name: S04
      include: route/s04.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S03
    - name: S05
      include: route/s05.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S04
    - name: S06
      include: route/s06.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S05
    - name: S07
      include: route/s07.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S06
    - name: S08
      include: route/s08.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S07
    - name: S09
      include: route/s09.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S08
    - name: S10
      include: route/s10.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S09
    - name: S11
      include: route/s11.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S10
    - name: S12
      include: route/s12.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S11
    - name: S13
      include: route/s13.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S12
    - name: S14
      include: route/s14.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S13
    - name: S15
      include: route/s15.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S14
    - name: S16
      include: route/s16.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S15
    - name: S17
      include: route/s17.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S16
    - name: S18
      include: route/s18.yaml
      overlap_spans: 3          # spans [assumed] a 3-span overlap with S17

pantographs:
  # [spec] "3-mass pantograph" as models/melton_like.yaml (its masses and springs [assumed] there)
  - masses_kg: [7.12, 6.0, 5.8]         # kg    [assumed] head, upper frame, lower frame (models/melton_like.yaml)
    stiffness_N_m: [9430, 14100, 0.1]   # N/m   [assumed] as models/melton_like.yaml
    damping_Ns_m: [0, 0, 70]            # N s/m [assumed] as models/melton_like.yaml
    static_force_N: 70                  # N     [assumed] as models/melton_like.yaml
    static_force_mass: 2                # -     [assumed] on the lower frame
    aero_coeff_Ns2_m2: 0.01301          # N s^2/m^2 [spec] as models/melton_like.yaml (40.1 N at 200 km/h)
    aero_mass: 2                        # -     [assumed] on the lower frame
    contact_stiffness_N_m: 50000        # N/m   [spec] as models/melton_like.yaml
    offset_m: 0                         # m     the leading pantograph
  # the second pantograph [assumed]: identical, 200 m behind, the spacing of
  # models/en50318_2002_two_pantographs.yaml (docs/real-lines.md: "typical spacings 8-200 m");
  # a run with the leading one only: --set 'pantographs=[...]' with the first item alone
  - masses_kg: [7.12, 6.0, 5.8]         # kg    as the leading one
    stiffness_N_m: [9430, 14100, 0.1]   # N/m   as the leading one
    damping_Ns_m: [0, 0, 70]            # N s/m as the leading one
    static_force_N: 70                  # N     as the leading one
    static_force_mass: 2                # -     as the leading one
    aero_coeff_Ns2_m2: 0.01301          # N s^2/m^2 as the leading one
    aero_mass: 2                        # -     as the leading one
    contact_stiffness_N_m: 50000        # N/m   as the leading one
    offset_m: 200                       # m     [assumed] 200 m behind the leading one

simulation:
  speed_kmh: 200              # km/h [assumed] a 200 km/h mainline (the issue's example speed)
  start_x_m: 0                # m    route chainage: from S01's first mast
  window_m: [8300, 11300]     # m    route chainage [assumed] a representative stretch: 3000 m around the neutral
                              #      section, with the overlaps in it (olesim check lists them)
  sample_hz: 1000             # Hz   [assumed] olesim's default output rate
  filter: fft                 #      [assumed] EN 50318's 20 Hz low pass, as the reference case
  cutoff_hz: 20               # Hz   [assumed] as the reference case
  element_max_m: 0.25         # m    [assumed] numerical choice of olesim, as the shipped models
  integrator: newmark         #      [assumed] the route integrator's (ole_route_simulate: Newmark)
  newmark_dt_s: 1.0e-3        # s    [assumed] olesim's default Newmark step
  hht_alpha: 0                # -    [assumed] average acceleration, as the shipped models
