# libskidloc_mrpt.so: the classes skidloc registers with MRPT (load with --plugins).
skidloc_add_plugin(skidloc_mrpt
  SOURCES
    src/CActionSkidSteerMovement.cpp
    src/CObservationSkidSteerState.cpp
    src/register.cpp
  DEPS skidloc::kinematics skidloc::estimation ${SKIDLOC_MRPT_CORE} ${SKIDLOC_MRPT_OBS} mrpt::maps)
