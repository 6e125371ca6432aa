name: standard
epoch_utc: "2008-01-08T00:00:00"
span_days: 30
output_step_s: 5
satellites:
  A:
    shape: ../shapes/standard.yaml
    c_d: 2.25
    r_gcrf_m: [1.04106912e6, 3.37233841e6, -5.87039994e6]
