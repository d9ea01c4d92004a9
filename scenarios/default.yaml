# fraccol default SUMO scenario: the signalised four-arm junction with its background demand,
# an IDM-driven ADS that turns left across two oncoming cars without yielding (ADS-initiated
# left turn across path) and, after the turn, a slow scripted car that cuts in just ahead of
# it (agent-initiated cut-in). Embedded in the binary at build time; give your own with
# `fraccol run FILE`.
#
# ---- File format ---------------------------------------------------------------------------
# Paths are relative to the scenario file. Every error names the file, the line and the key.
# Everything is checked before SUMO starts: unknown keys, types, numbers, that every file
# exists and that every edge named below is a (non-internal) edge of the network.
#
#   name: text              optional; default: the file's stem
#   release: text           optional; the ADS configuration under test, part of the run id
#                           (<name>-<release>-s<seed>), so that `fraccol compare` can pair
#                           two releases' runs by scenario and seed
#   network: FILE           the .net.xml, or
#   sumocfg: FILE           a SUMO configuration run unchanged (exactly one of the two): its
#                           net-file, route-files and additional-files are read from it
#                           (relative to it; it is never written to), and its step-length,
#                           end and seed are the defaults of the keys below
#   routes: [FILE, ...]     optional; background demand (.rou.xml); not with sumocfg
#   additional: [FILE, ...] optional; vTypes, TLS programs (after the sumocfg's, if any)
#   step_length: s          in (0, 1] seconds; default 0.1
#   end: s                  > 0 seconds; default 120
#   seed: n                 whole number ≥ 0; default 1
#   sumo_args: [text, ...]  optional; extra SUMO options, appended verbatim
#   ads:                    the vehicle under test (required)
#     id: text              default: ads
#     vtype: text           a vType of the route/additional files or built in; DEFAULT_VEHTYPE
#     route: [edge, ...]    the edges it drives, or
#     from: edge            ... from and to: routed by SUMO (exactly one of the two forms)
#     to: edge
#     depart: s             ≥ 0 and before `end`; default 0
#     depart_lane: text     SUMO departLane: a lane index or random, free, allowed, best, first;
#                           default best
#     depart_pos: text      SUMO departPos: metres or random, free, random_free, base, last,
#                           stop; default base
#     depart_speed: text    SUMO departSpeed: m/s ≥ 0 or random, max, desired, speedLimit, last,
#                           avg; default max (each checked before SUMO starts)
#     policy: sumo | idm | external
#                           sumo: SUMO's own models drive it; idm: fraccol's IDM controller;
#                           external: your ADS over TCP (README "Bring your own ADS")
#     params: {key: x}      policy parameters, numbers. idm: max_accel, comfort_decel,
#                           max_decel [m/s²], desired_gap [m], time_headway [s], delta,
#                           desired_speed [m/s] (0: speed_factor × speed limit), speed_factor,
#                           latency [s] (ads_policy.cc)
#     external:             policy external only, all optional: listen (HOST:PORT, default
#                           127.0.0.1:0), command (shell), workdir (default: this file's
#                           directory), connect_timeout [s] (30), step_timeout [s] (10),
#                           radius [m] (100)
#   initiators:             optional list of scripted vehicles or persons
#     - id: text            required; unique, and not the ADS's id
#       person: bool        default false; a pedestrian walking `route`
#       vtype: text         default DEFAULT_VEHTYPE (DEFAULT_PEDTYPE for a person)
#       route: [edge, ...]  required; the edges it drives or walks
#       depart, depart_lane, depart_pos, depart_speed: as for the ADS (a person's depart_pos
#                           is metres along its first edge, or base)
#       ignore_rules: bool  default false; ignore right of way and signals from the start
#                           (a vehicle only: a person keeps to its vType's junction model,
#                           e.g. jmIgnoreFoeProb, jmDriveAfterRedTime)
#       trigger:            starts the action; required with an action, refused for a person
#                           without one (it walks from `depart`); exactly one of
#         time: s           at this simulation time (≥ 0, before `end`)
#         ads_within: m     when the ADS comes within this distance (> 0)
#       action:             required for a vehicle (a person: none, or a speed), one of
#         brake: a          decelerate at a m/s² (> 0) to a stop
#         lane_change: n    change by n lanes (+1 left, -1 right), a lateral motion of
#         duration: s       s seconds (optional, > 0; default 2; SUMO's continuous lane
#                           change, --lanechange.duration, is turned on when not given)
#         speed: v          hold v m/s (≥ 0), ignoring right of way (a person: walk at up
#                           to v m/s)
#
# Networks (networks/): signalised, tjunction, arterial, highway; their edge ids are those of
# the .edg.xml beside each .net.xml. Here (signalised): <arm>_in toward the centre, <arm>_out
# away from it, arms n, e, s, w; lane 0 is the sidewalk, lanes 1 and 2 carry traffic (left
# turns from lane 2).

name: default
# Mixed, on the signalised junction, in the N-S permissive stage (11-38 s, left turns 'g'):
# 1. ADS-initiated (LTAP/OD, taxonomy #16 with the ADS as the turner): the ADS (IDM, speed
#    mode 0: no right-of-way logic under it) turns left from s_in into w_out across two cars
#    going straight south on green, the second about 1.5 s behind the first, so that the ADS
#    still meets one of them when background traffic slows it by half a second (with the
#    first alone, seeds 9, 10, 31 and 40 of 1-40 had no ADS-initiated conflict).
# 2. Agent-initiated (cut-in, taxonomy #8): on w_out the ADS, back at speed in lane 2,
#    overtakes a car crawling at 7 m/s in lane 1, which changes left into its lane when the
#    ADS is 13 m behind (centre to centre). --lanechange.duration makes that a 2 s lateral
#    motion, not a jump (as in scenarios/cut_in.yaml).
# Expected at seeds 1-3: left_turn_across_path_opposite, initiator ads, responders oncoming
# (contact) and oncoming_2; cut_in, initiator cutter, responder ads (TTC ≈ 0.6 s, avoided).
# Checked at seeds 1-40: two fail, each with a background car queued ahead of the ADS or of
# oncoming (33, 34).
network: ../networks/signalised/signalised.net.xml
routes: [demand/signalised_light.rou.xml]
additional: [vtypes.add.xml]
step_length: 0.1
end: 40
seed: 2
sumo_args: [--lanechange.duration, "2"]

ads:
  id: ads
  vtype: ads_car
  route: [s_in, w_out]
  depart: 8.0
  depart_lane: "2"
  depart_pos: "0"
  depart_speed: max
  policy: idm
  params: {max_decel: 6.0, latency: 0.3, desired_gap: 2.0, time_headway: 1.2}

initiators:
  # Oncoming through traffic the ADS turns across: it departs opposite the ADS and as
  # fast, so both reach the junction together.
  - id: oncoming
    vtype: scripted_car
    route: [n_in, s_out]
    depart: 8.0
    depart_lane: "1"
    depart_pos: "0"
    depart_speed: max
    trigger: {ads_within: 80.0}
    action: {speed: 13.89}
  # Inserted behind oncoming at the speed SUMO deems safe (≈ 12 m/s), hence ≈ 1.5 s behind.
  - id: oncoming_2
    vtype: scripted_car
    route: [n_in, s_out]
    depart: 9.0
    depart_lane: "1"
    depart_pos: "0"
    depart_speed: max
    trigger: {ads_within: 80.0}
    action: {speed: 13.89}
  # The slow car on the ADS's exit, 50 m in when the ADS enters the junction.
  - id: cutter
    vtype: scripted_car_7
    route: [w_out]
    depart: 22.0
    depart_lane: "1"
    depart_pos: "50"
    depart_speed: "7"
    trigger: {ads_within: 13.0}
    action: {lane_change: 1, duration: 2.0}
