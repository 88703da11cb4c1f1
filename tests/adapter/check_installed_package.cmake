# Installs the orbgpu_orbslam3 component and the orbgpu package it builds on into a scratch
# prefix, then builds and runs the consumer project against it. Run with -DBUILD_DIR= -DSCRATCH= -DCONSUMER_DIR=.
file(REMOVE_RECURSE ${SCRATCH})
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--component;orbgpu;--prefix;${SCRATCH}/prefix"
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--component;orbgpu_orbslam3;--prefix;${SCRATCH}/prefix"
    "${CMAKE_COMMAND};-S;${CONSUMER_DIR};-B;${SCRATCH}/build;-DCMAKE_PREFIX_PATH=${SCRATCH}/prefix"
    "${CMAKE_COMMAND};--build;${SCRATCH}/build"
    "${SCRATCH}/build/consumer")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${step}")
  endif()
endforeach()
