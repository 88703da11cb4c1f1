# cmake -P test of datasets.cmake: download (file:// URL), verify and unpack a local archive.
#   cmake [-DORBGPU_DATASETS_FILE=<datasets.cmake>] [-DWORK_DIR=<scratch dir>] -P test_download.cmake
cmake_minimum_required(VERSION 3.18)

if(NOT ORBGPU_DATASETS_FILE)
  get_filename_component(ORBGPU_DATASETS_FILE "${CMAKE_CURRENT_LIST_DIR}/../../datasets.cmake" ABSOLUTE)
endif()
if(NOT WORK_DIR)
  set(WORK_DIR "${CMAKE_CURRENT_BINARY_DIR}/datasets_test")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/source")

function(expect condition_text)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "test_download: expectation failed: ${condition_text}")
  endif()
endfunction()

# Runs orbgpu_dataset in a child CMake through the script entry of datasets.cmake and
# stores its exit code and output.
function(run_child out_rc out_log)
  execute_process(
    COMMAND "${CMAKE_COMMAND}" ${ARGN} -P "${ORBGPU_DATASETS_FILE}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_rc} "${rc}" PARENT_SCOPE)
  set(${out_log} "${out}${err}" PARENT_SCOPE)
endfunction()

function(make_archive archive)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E tar czf "${archive}" mav0
                  WORKING_DIRECTORY "${WORK_DIR}/source" RESULT_VARIABLE rc)
  expect("tar of the test tree succeeds" rc EQUAL 0)
endfunction()

# A miniature EuRoC sequence.
set(csv "#timestamp [ns],filename\n1403636579763555584,1403636579763555584.png\n")
file(WRITE "${WORK_DIR}/source/mav0/cam0/data.csv" "${csv}")
file(WRITE "${WORK_DIR}/source/mav0/cam0/data/1403636579763555584.png" "not really a png")
file(WRITE "${WORK_DIR}/source/mav0/imu0/data.csv" "#timestamp [ns],w_RS_S_x [rad s^-1]\n")
set(archive "${WORK_DIR}/MH_01_easy.tar.gz")
make_archive("${archive}")
file(SHA256 "${archive}" hash)
file(SIZE "${archive}" size)
set(url "file://${archive}")

include("${ORBGPU_DATASETS_FILE}")

# 1. The right hash and size: downloaded, verified and unpacked.
orbgpu_dataset(EUROC MH_01_easy DESTINATION "${WORK_DIR}/good" URL "${url}"
               SHA256 ${hash} SIZE ${size} RESULT_VARIABLE root)
expect("RESULT_VARIABLE is the sequence root" root STREQUAL "${WORK_DIR}/good/MH_01_easy")
foreach(file mav0/cam0/data.csv mav0/cam0/data/1403636579763555584.png mav0/imu0/data.csv)
  expect("${file} is unpacked" EXISTS "${root}/${file}")
endforeach()
file(READ "${root}/mav0/cam0/data.csv" unpacked_csv)
expect("unpacked content equals the original" unpacked_csv STREQUAL csv)
expect("archive kept for later runs" EXISTS "${WORK_DIR}/good/.downloads/MH_01_easy.tar.gz")

# 2. A second call reuses the verified archive and does not unpack again.
file(WRITE "${root}/mav0/marker.txt" "kept")
orbgpu_dataset(EUROC MH_01_easy DESTINATION "${WORK_DIR}/good" URL "${url}" SHA256 ${hash})
expect("second call leaves the tree alone" EXISTS "${root}/mav0/marker.txt")

# 3. A wrong hash fails and unpacks nothing.
string(REPEAT "0" 64 wrong_hash)
run_child(rc log -DORBGPU_DATASET_KIND=EUROC -DORBGPU_DATASET_NAME=MH_01_easy
          "-DORBGPU_DATASET_DESTINATION=${WORK_DIR}/bad_hash" "-DORBGPU_DATASET_URL=${url}"
          -DORBGPU_DATASET_SHA256=${wrong_hash})
expect("wrong SHA-256 fails" NOT rc EQUAL 0)
expect("wrong SHA-256 is reported" log MATCHES "[Hh][Aa][Ss][Hh]")
expect("nothing unpacked after a wrong hash" NOT EXISTS "${WORK_DIR}/bad_hash/MH_01_easy/mav0")

# 4. A wrong size fails.
math(EXPR wrong_size "${size} + 1")
run_child(rc log -DORBGPU_DATASET_KIND=EUROC -DORBGPU_DATASET_NAME=MH_01_easy
          "-DORBGPU_DATASET_DESTINATION=${WORK_DIR}/bad_size" "-DORBGPU_DATASET_URL=${url}"
          -DORBGPU_DATASET_SIZE=${wrong_size})
expect("wrong size fails" NOT rc EQUAL 0)
expect("wrong size is reported" log MATCHES "size mismatch")

# 5. Without a known hash, the first download records it and later runs verify against it.
set(record "${WORK_DIR}/first/.downloads/MH_01_easy.tar.gz.sha256")
run_child(rc log -DORBGPU_DATASET_KIND=EUROC -DORBGPU_DATASET_NAME=MH_01_easy
          "-DORBGPU_DATASET_DESTINATION=${WORK_DIR}/first" "-DORBGPU_DATASET_URL=${url}")
expect("download without a hash succeeds: ${log}" rc EQUAL 0)
expect("hash recorded next to the archive" EXISTS "${record}")
file(READ "${record}" recorded)
expect("recorded hash is the archive's" recorded MATCHES "^${hash}")
expect("unpacked without a hash" EXISTS "${WORK_DIR}/first/MH_01_easy/mav0/cam0/data.csv")
# The server copy changes and the local one is damaged: the re-download must be rejected.
file(WRITE "${WORK_DIR}/source/mav0/extra.txt" "changed upstream")
make_archive("${archive}")
file(WRITE "${WORK_DIR}/first/.downloads/MH_01_easy.tar.gz" "damaged")
run_child(rc log -DORBGPU_DATASET_KIND=EUROC -DORBGPU_DATASET_NAME=MH_01_easy
          "-DORBGPU_DATASET_DESTINATION=${WORK_DIR}/first" "-DORBGPU_DATASET_URL=${url}")
expect("archive not matching the recorded hash fails" NOT rc EQUAL 0)

# 6. Bad arguments are rejected with a clear message.
run_child(rc log -DORBGPU_DATASET_KIND=EUROC -DORBGPU_DATASET_NAME=MH_99_nope
          "-DORBGPU_DATASET_DESTINATION=${WORK_DIR}/nope")
expect("unknown sequence fails" NOT rc EQUAL 0)
expect("unknown sequence is named" log MATCHES "MH_99_nope")
run_child(rc log -DORBGPU_DATASET_KIND=TUMVI -DORBGPU_DATASET_NAME=room7
          "-DORBGPU_DATASET_DESTINATION=${WORK_DIR}/nope")
expect("unknown TUM-VI room fails" NOT rc EQUAL 0)
run_child(rc log "-DORBGPU_DATASET_KIND=KITTI_ODOMETRY_GRAY"
          "-DORBGPU_DATASET_DESTINATION=${WORK_DIR}/kitti" "-DORBGPU_DATASET_URL=file://${WORK_DIR}/missing.zip")
expect("missing file:// source fails" NOT rc EQUAL 0)
expect("failed download is reported" log MATCHES "download of")

file(REMOVE_RECURSE "${WORK_DIR}")
message(STATUS "test_download: all checks passed")
