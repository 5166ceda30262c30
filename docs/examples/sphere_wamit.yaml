# sphere_capytaine.yaml with the sphere's WAMIT run (nondimensional files,
# dimensionalised with the case's water_density and gravity).
base: sphere_capytaine.yaml
name: WEC-Sim sphere, regular wave, WAMIT database
potential:
  database: ../../data/bem_formats/wecsim_sphere/wamit/sphere
