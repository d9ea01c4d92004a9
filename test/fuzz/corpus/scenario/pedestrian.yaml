# Pedestrian mid-block (taxonomy #26): on the arterial a pedestrian walks west along the
# north sidewalk and crosses the street on the unmarked mid-block crossing :MID_c0 (priority
# 0: traffic keeps right of way) without waiting for a gap (vType reckless_ped,
# jmIgnoreFoeProb 1); having crossed the westbound lane, it steps into the eastbound lane
# just ahead of the IDM-driven ADS coming east at 16.7 m/s.
# Expected: pedestrian_midblock, initiator walker, responder ads. Format: scenarios/default.yaml.
name: pedestrian
network: ../networks/arterial/arterial.net.xml
routes: [demand/arterial_light.rou.xml]
additional: [vtypes.add.xml]
step_length: 0.1
end: 30
seed: 1

ads:
  id: ads
  vtype: ads_car
  route: [eb_2, eb_3, eb_4]
  depart: 2.0
  depart_pos: "0"
  depart_speed: max
  policy: idm
  params: {time_headway: 1.2, desired_gap: 2.0, max_decel: 6.0, latency: 0.3}

initiators:
  - id: walker
    person: true
    vtype: reckless_ped
    route: [wb_2, eb_3]
    depart: 0.0
    depart_pos: "181.5"
