resolution_deg: 10.0
sample_spacing_m: 0.05
