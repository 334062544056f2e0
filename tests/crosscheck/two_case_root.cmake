# Included by the cross-check scripts that need a small root: WORK emptied, and
# ${root} (WORK/root) holding the reference shaders and two Lambert cases, a
# point light on a sphere and an off-axis cube close up: one browser page, quick.
file(REMOVE_RECURSE "${WORK}")
set(root "${WORK}/root")
file(COPY "${SOURCE}/shaders" DESTINATION "${root}")
foreach(c sphere-point cube-offaxis-close)
  file(COPY "${SOURCE}/cases/lambert/${c}.toml" DESTINATION "${root}/cases/lambert")
endforeach()
