# Cyclist same direction (taxonomy #30): at the T-junction, a cyclist rides east on w_in, the
# ADS's lane, ahead of the IDM-driven ADS, which closes in from behind and follows it; when the
# ADS is within 12 m the cyclist brakes hard (5 m/s²) to a stop in the lane.
# Expected: cyclist_same_direction, initiator ads, responder cyclist (taxonomy #30: the
# vehicle, the cyclist not having swerved). Format: scenarios/default.yaml.
name: cyclist_ahead
network: ../networks/tjunction/tjunction.net.xml
routes: [demand/tjunction_light.rou.xml]
additional: [vtypes.add.xml]
step_length: 0.1
end: 30
seed: 1

ads:
  id: ads
  vtype: ads_car
  route: [w_in, e_out]
  depart: 2.0
  depart_pos: "0"
  depart_speed: max
  policy: idm
  params: {time_headway: 1.2, desired_gap: 2.0, max_decel: 6.0, latency: 0.3}

initiators:
  - id: cyclist
    vtype: scripted_bike
    route: [w_in, e_out]
    depart: 0.0
    depart_pos: "60"
    depart_speed: max
    trigger: {ads_within: 12.0}
    action: {brake: 5.0}
