# sphere_capytaine.yaml with the sphere's NEMOH v3.0.2 run (the run's folder:
# Nemoh.cal, Results/, Mesh/KH.dat).
base: sphere_capytaine.yaml
name: WEC-Sim sphere, regular wave, NEMOH database
potential:
  database: ../../data/bem_formats/wecsim_sphere/nemoh_v3.0.2
