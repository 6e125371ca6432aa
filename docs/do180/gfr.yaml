# d/o 180 recovery of one month of the paper's orbit (standard shape, free-flying): docs/do180/README.md
max_degree: 180
iterations: 4
stochastic_model: welch
model_degree: 40
formal_errors: true
