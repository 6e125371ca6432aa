,defaults &d {resolu-ion_deĞ: 5.0}
redes