# fraccol example sweep: three networks (a generated 4×4 grid, a generated spider web, the
# shipped signalised junction), two background demand levels, three initiator mixes (none, a
# lead braking hard ahead of the ADS, a slow car cutting in), two IDM releases and five seeds:
# 2·3·2·5 = 60 runs on each generated network and 2·2·2·5 = 40 on the junction (no cut-in
# there: its lane 0 is a sidewalk and lane 2 turns left only), 160 runs of 60 s simulated.
#   fraccol sweep scenarios/sweeps/example.yaml --out out/example --jobs 2
# Measured on this project's 2-core machine with --jobs 2 (SUMO 1.15): 20 s wall for all 160
# runs (0.1-0.7 s each), generating 2 networks and 30 demand files; 217 conflicts, fc 67.4.
# Format: scenarios/sweeps/smoke.yaml.

name: example
end: 60
seeds: {from: 1, count: 5}

networks:
  - name: grid4
    generate:
      kind: grid
      seed: 1
      options: {grid.number: 4, grid.length: 200, default.lanenumber: 2, default.speed: 13.89}
  - name: spider
    generate:
      kind: spider
      seed: 1
      options: {spider.arm-number: 5, spider.circle-number: 3, spider.space-radius: 120,
                spider.omit-center: true, default.lanenumber: 2, default.speed: 13.89}
  - name: signalised
    file: ../../networks/signalised/signalised.net.xml
    ads_route: [s_in, n_out]
    initiators: [none, lead_brake]

demand:
  - {name: light, period: 4.0}
  - {name: heavy, period: 1.5}

releases:
  - {name: idm_a, policy: idm, params: {max_decel: 6.0, latency: 0.3, desired_gap: 2.0, time_headway: 1.2}}
  - {name: idm_slow, policy: idm, params: {max_decel: 4.0, latency: 1.0, desired_gap: 2.0, time_headway: 1.2}}

initiators:
  - {name: none, actors: []}
  # A slow lead (7 m/s) 40 m ahead that brakes at 8 m/s² when the ADS has closed to 20 m.
  - name: lead_brake
    actors: [{kind: lead_brake, vtype: scripted_car_7, gap: 40, decel: 8.0, ads_within: 20}]
  # A slow car 25 m ahead in the left lane that changes into the ADS's lane (the right one)
  # when the ADS is 12 m behind it.
  - name: cut_in
    actors: [{kind: cut_in, vtype: scripted_car_7, ads_lane: 0, from_lane: 1, gap: 25, speed: 7,
              ads_within: 12}]
