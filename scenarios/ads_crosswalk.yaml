# ADS-initiated crosswalk conflict (taxonomy #25, a turning vehicle and a pedestrian on the
# crosswalk): at the signalised junction, in the N-S permissive stage, the IDM-driven ADS
# turns right from s_in into e_out on its 'g' (right turns yield to the parallel crosswalk)
# while a pedestrian who has the walk signal (east crosswalk :C_c1, walk 11-28 s) steps
# onto the crosswalk from the south-east corner. The ADS sees only its leader and SUMO's
# right-of-way logic is off under it (speed mode 0): it does not yield.
# Expected: pedestrian_crosswalk_turning, initiator ads, responder walker.
# Format: scenarios/default.yaml.
name: ads_crosswalk
network: ../networks/signalised/signalised.net.xml
routes: [demand/signalised_light.rou.xml]
additional: [vtypes.add.xml]
step_length: 0.1
end: 35
seed: 2

ads:
  id: ads
  vtype: ads_car
  route: [s_in, e_out]
  depart: 8.0
  depart_lane: "1"
  depart_pos: "0"
  depart_speed: max
  policy: idm
  params: {time_headway: 1.2, desired_gap: 2.0, max_decel: 6.0, latency: 0.3}

initiators:
  # Walking north along the east side of the south arm toward the crosswalk, which it
  # reaches on the walk signal about as the ADS reaches the junction.
  - id: walker
    person: true
    vtype: scripted_ped
    route: [s_in, n_out]
    depart: 8.0
    depart_pos: "177"
