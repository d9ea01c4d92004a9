# ADS-initiated crosswalk conflict with a vehicle going straight (taxonomy #24): at the
# signalised junction, in the N-S stage (E-W red from 0 to 44 s), the IDM-driven ADS (speed
# mode 0, it sees only its leader) comes west along e_in and crosses its stop line on red,
# straight through the east crosswalk :C_c1 on which a pedestrian walks on its walk signal
# (11-28 s), as in ads_crosswalk. The ADS's link is straight and red, the pedestrian's
# crossing green: the ADS does not yield.
# Expected: pedestrian_crosswalk_straight, initiator ads, responder walker.
# Format: scenarios/default.yaml.
name: ads_crosswalk_straight
network: ../networks/signalised/signalised.net.xml
routes: [demand/signalised_light.rou.xml]
additional: [vtypes.add.xml]
step_length: 0.1
end: 35
seed: 2

ads:
  id: ads
  vtype: ads_car
  route: [e_in, w_out]
  depart: 8.5
  depart_lane: "1"
  depart_pos: "0"
  depart_speed: max
  policy: idm
  params: {time_headway: 1.2, desired_gap: 2.0, max_decel: 6.0, latency: 0.3}

initiators:
  # Walking north along the east side of the south arm onto the east crosswalk, which it
  # reaches on the walk signal about as the ADS reaches the junction.
  - id: walker
    person: true
    vtype: scripted_ped
    route: [s_in, n_out]
    depart: 0.0
    depart_pos: "177"
