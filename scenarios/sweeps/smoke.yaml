# fraccol smoke sweep: 8 short runs over two networks, both kinds of cell. The default
# scenario as it is (its signalised junction, demand and initiators: an ADS-initiated left
# turn and an agent-initiated cut-in), and a generated 3×3 grid with randomTrips demand and a
# slow lead that brakes hard in front of the ADS; each under two IDM releases, seeds 1 and 2.
#   fraccol sweep scenarios/sweeps/smoke.yaml --out out/smoke --jobs 2
# Measured on this project's 2-core machine (SUMO 1.15): a run of either cell (40 s simulated)
# takes 0.15-0.3 s wall idle, ≈ 0.5 s with the machine busy; generating the grid 0.05-0.15 s,
# one seed's demand 0.2-0.5 s; the sweep 5 s with --jobs 2.
#
# ---- Sweep file format ---------------------------------------------------------------------
# A sweep is a matrix. Every network is run with each of its demand levels × initiator mixes,
# × every release × every seed, in that order, seeds fastest (a run's index is its position).
# Run `<network>-<demand>-<mix>-<release>-s<seed>` is scenario `<network>-<demand>-<mix>`
# with release `<release>`: the run id `fraccol run` gives it. Each run is one `fraccol run`
# process on a scenario file written into its run directory (scenarios/default.yaml format,
# absolute paths); generated networks and demand are cached under DIR/inputs/ by file name
# (<network>.net.xml, <network>-<demand>-s<seed>.rou.xml): delete that folder after changing
# a `generate:` or a `period:`. Paths are relative to this file. Every error names the file,
# the line and the key, and is reported before anything runs (exit 2).
#
#   name: text              optional; default: the file's stem
#   end: s                  required, > 0: simulated seconds of every run (a scenario
#                           network's own end is replaced)
#   step_length: s          optional, in (0, 1]; default 0.1, or a scenario network's own
#   ads_depart: s           optional, ≥ 0 and before `end`; default 0: when the ADS (and its
#                           mix's actors) depart on a network that is not a scenario
#   seeds: [n, ...]         required: whole numbers ≥ 0, each once, run in this order; or
#                           {from: n, count: k} (k consecutive seeds, 1 ≤ k ≤ 10^6). A run's
#                           seed is SUMO's and randomTrips'
#   sumo_args: [text, ...]  optional; SUMO options appended to every run's
#
# Names (of networks, demand levels, releases, mixes) are made of A-Z a-z 0-9 _ . (they name
# directories and are joined with '-'), unique within their list.
#
#   networks:               required, at least one; each exactly one of file, generate, scenario
#     - name: text
#       file: FILE          a SUMO .net.xml. The ADS (id ads) drives
#       ads_route: [e, ...]   these edges (optional; checked against the network), else the
#                             route with the most edges of the run's generated demand (the
#                             first such: it changes with the seed and demand level, and the
#                             background vehicle that drives it may delay the ADS's insertion,
#                             recorded in summary.json). It departs at ads_depart from the
#                             start of the route's first edge at full speed, vType ads_car, in
#                             SUMO's best lane (with actors: see below)
#       generate:           a network built with netgenerate, once per sweep:
#         kind: grid | spider | random   (netgenerate --grid / --spider / --rand)
#         seed: n           netgenerate --seed; default 1
#         options: {opt: value}  netgenerate options without the "--" (grid.number: 3,
#                           grid.length: 150, default.lanenumber: 2, spider.omit-center:
#                           true, ...); not the kind, seed or output, and a grid./spider./
#                           rand. option only with its kind. The ADS's route is drawn from
#                           the demand as for a file without ads_route
#       scenario: FILE      a scenario file (scenarios/default.yaml format) as the cell: its
#                           network, routes, additional files, ADS route and departure,
#                           initiators and sumo_args. A generated demand level replaces its
#                           routes (randomTrips on its network), a mix other than `scenario`
#                           its initiators (placed along its ADS's route). Its ADS and
#                           initiators must depart (and time triggers fire) before `end`
#       demand: [name, ...]      optional; the demand levels this network runs (default all)
#       initiators: [name, ...]  optional; the mixes this network runs (default all)
#
#   demand:                 required: background demand levels
#     - name: text
#       period: s           > 0: one vehicle every `period` s over [0, end), by
#                           $SUMO_HOME/tools/randomTrips.py -n NET --seed <run seed>
#                           --period s --begin 0 --end <end> -r ROUTES --validate (routed by
#                           duarouter; trips between passenger edges; ids 0, 1, ...)
#     - name: scenario      (no period) a scenario network's own routes, unchanged
#
#   releases:               required: the ADS configurations under test, the scenario's `ads:`
#     - name: text          keys: they replace a scenario network's ADS policy and params
#       policy: sumo | idm  default sumo
#       vtype: text         optional; default ads_car (scenarios/vtypes.add.xml), or a
#                           scenario network's own
#       params: {key: x}    policy parameters (scenarios/default.yaml lists them)
#
#   initiators:             required: scripted initiator mixes
#     - name: text
#       actors: [...]       placed along the ADS's route, departing with it; [] for none.
#                           Actor i is initiator `<kind>_<i>`; `gap` is how far its front
#                           departs ahead of the ADS's front along the ADS's route (it
#                           starts on a later edge of the route when the gap is longer than
#                           the first edge; the junctions between are not counted)
#         - kind: lead_brake  a lead in the ADS's lane, at full speed; when the ADS is
#                             within ads_within m it brakes at `decel` to a stop. With
#                             actors the ADS departs in the mix's cut_in ads_lane, or in a
#                             scenario's own lane index, else in the lane that follows its
#                             route furthest without a lane change (the network's
#                             connections; the rightmost of equals): SUMO's "best" would put
#                             the lead and the ADS in two lanes when two lead on. A lead that
#                             starts on a later edge takes that edge's such lane ("first",
#                             the rightmost a car may use, on the route's last edge)
#           gap: m            > 0
#           decel: m/s²       > 0
#           ads_within: m     > 0
#           vtype: text       optional; default scripted_car (scenarios/vtypes.add.xml)
#         - kind: cut_in      departs in from_lane at `speed`, the ADS in ads_lane (lane
#                             indices from 0, rightmost; every cut_in of a mix has the same
#                             ads_lane); when the ADS is within ads_within m it changes by
#                             ads_lane − from_lane lanes over 2 s (--lanechange.duration 2)
#           ads_lane: n, from_lane: n   whole numbers, different
#           gap: m            > 0
#           speed: m/s        ≥ 0, its departure speed (it then drives as its vType does:
#                             scripted_car_7 keeps to 7 m/s, so the ADS closes in)
#           ads_within: m     > 0
#           vtype: text       optional; default scripted_car
#     - name: scenario        (no actors) a scenario network's own initiators
#     Lanes and positions are checked when a run's scenario is written (a lane the edge does
#     not have, a route too short for the gap: the run fails with the reason).
#
#   filters:                optional: what every run keeps (fraccol run --keep-*; all set
#                           ones must hold)
#     types: [type, ...]    conflict types (the 32 names of risk/conflict.h), any of them
#     ads_role: [role, ...] initiator, responder, neither, any of them
#     min_fc: x             in [0, 1]: fc at least x
#
# Combinations no run can be made of are errors, never skipped: demand or mix `scenario` on a
# network that is not a scenario; a generated demand level on a scenario that runs a sumocfg
# (its demand is the configuration's); a mix with actors on a scenario whose ADS is routed
# from/to (no route to place them on). Select each network's demand levels and mixes with its
# `demand:` and `initiators:` to avoid them, as below.

name: smoke
end: 40
seeds: [1, 2]

networks:
  - name: default
    scenario: ../default.yaml
    demand: [scenario]
    initiators: [scenario]
  - name: grid3
    generate:
      kind: grid
      seed: 1
      options: {grid.number: 3, grid.length: 150, default.lanenumber: 2}
    demand: [light]
    initiators: [lead_brake]

demand:
  - {name: light, period: 4.0}
  - {name: scenario}

releases:
  # The default scenario's IDM parameters, and a release that brakes less and reacts later.
  - {name: idm_a, policy: idm, params: {max_decel: 6.0, latency: 0.3, desired_gap: 2.0, time_headway: 1.2}}
  - {name: idm_slow, policy: idm, params: {max_decel: 4.0, latency: 1.0, desired_gap: 2.0, time_headway: 1.2}}

initiators:
  # A slow lead (scripted_car_7 keeps to 7 m/s) 40 m ahead; the ADS closes in at up to
  # 13.9 m/s and the lead brakes at 8 m/s² when it is 20 m behind (centre to centre).
  - name: lead_brake
    actors: [{kind: lead_brake, vtype: scripted_car_7, gap: 40, decel: 8.0, ads_within: 20}]
  - {name: scenario}
