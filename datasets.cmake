# datasets.cmake: fetch real benchmark datasets and generate synthetic ones.
#
# Including this file only defines functions; nothing is downloaded unless they are called.
#
#   orbgpu_dataset(<KIND> [<name>] DESTINATION <dir>
#                  [URL <url>] [SHA256 <hash>] [SIZE <bytes>] [DOWNLOAD_DIR <dir>]
#                  [RESOLUTION 512|1024] [TARGET <target>] [RESULT_VARIABLE <var>])
#
#     KIND EUROC               <name> = MH_01_easy ... V2_03_difficult -> <dir>/<name>/mav0
#     KIND TUMVI               <name> = room1 ... room6 (EuRoC export) -> <dir>/dataset-<name>_512_16/mav0
#     KIND KITTI_ODOMETRY_GRAY (no name, all 22 sequences)           -> <dir>/kitti_odometry/dataset
#     KIND KITTI_ODOMETRY_POSES (ground truth of sequences 00-10)    -> <dir>/kitti_odometry/dataset
#
#   The archive is downloaded to DOWNLOAD_DIR (default <dir>/.downloads), checked against
#   SIZE and SHA256 when given, and unpacked. Without SHA256 the hash of the first download
#   is recorded in <archive>.sha256 and later runs verify the archive against it. URL
#   replaces the official address, e.g. a mirror or a file:// URL. Without TARGET the work
#   happens when the function is called (at configure time); with TARGET it is deferred
#   to a custom target of that name. RESULT_VARIABLE receives the unpacked root directory.
#
#   orbgpu_synthetic_dataset(NAME <target> DESTINATION <dir> DURATION <s> SEED <n>
#                            PRESET handheld|drone|loop [CAMERAS 1|2] [WIDTH <px>]
#                            [HEIGHT <px>] [NOISE <sigma>] [NO_BLUR] [ALL])
#
#     Adds the custom target <target> that runs orbgpu-synth into <dir> (<dir>/mav0).
include_guard(GLOBAL)
if(CMAKE_VERSION VERSION_LESS 3.18)
  message(FATAL_ERROR "datasets.cmake needs CMake 3.18 or newer (file(ARCHIVE_EXTRACT))")
endif()

# Official locations; checksums are not published for these archives, so the hash of
# the first download is recorded instead (pass SHA256 to pin one).
function(_orbgpu_dataset_source kind name resolution out_url out_subdir)
  set(euroc_sequences
      MH_01_easy MH_02_easy MH_03_medium MH_04_difficult MH_05_difficult
      V1_01_easy V1_02_medium V1_03_difficult V2_01_easy V2_02_medium V2_03_difficult)
  set(tumvi_rooms room1 room2 room3 room4 room5 room6)
  if(kind STREQUAL "EUROC")
    list(FIND euroc_sequences "${name}" index)
    if(index EQUAL -1)
      message(FATAL_ERROR "orbgpu_dataset: unknown EuRoC sequence '${name}' "
                          "(expected one of: ${euroc_sequences})")
    endif()
    if(name MATCHES "^MH_")
      set(group machine_hall)
    elseif(name MATCHES "^V1_")
      set(group vicon_room1)
    else()
      set(group vicon_room2)
    endif()
    set(url "http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/${group}/${name}/${name}.zip")
    set(subdir "${name}")
  elseif(kind STREQUAL "TUMVI")
    list(FIND tumvi_rooms "${name}" index)
    if(index EQUAL -1)
      message(FATAL_ERROR "orbgpu_dataset: unknown TUM-VI sequence '${name}' "
                          "(expected one of: ${tumvi_rooms})")
    endif()
    if(NOT resolution MATCHES "^(512|1024)$")
      message(FATAL_ERROR "orbgpu_dataset: TUM-VI RESOLUTION must be 512 or 1024, got '${resolution}'")
    endif()
    set(url "https://vision.in.tum.de/tumvi/exported/euroc/${resolution}_16/dataset-${name}_${resolution}_16.tgz")
    set(subdir "")  # the archive has its own top-level directory
  elseif(kind STREQUAL "KITTI_ODOMETRY_GRAY")
    set(url "https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip")
    set(subdir "kitti_odometry")
  elseif(kind STREQUAL "KITTI_ODOMETRY_POSES")
    set(url "https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip")
    set(subdir "kitti_odometry")
  else()
    message(FATAL_ERROR "orbgpu_dataset: unknown dataset kind '${kind}' "
                        "(expected EUROC, TUMVI, KITTI_ODOMETRY_GRAY or KITTI_ODOMETRY_POSES)")
  endif()
  set(${out_url} "${url}" PARENT_SCOPE)
  set(${out_subdir} "${subdir}" PARENT_SCOPE)
endfunction()

# Checks an existing archive against the expected size and hash; sets ${out_ok}.
function(_orbgpu_archive_matches archive sha256 size out_ok)
  set(ok TRUE)
  if(size)
    file(SIZE "${archive}" actual_size)
    if(NOT actual_size EQUAL size)
      set(ok FALSE)
    endif()
  endif()
  if(ok AND sha256)
    file(SHA256 "${archive}" actual_hash)
    string(TOLOWER "${sha256}" sha256)
    if(NOT actual_hash STREQUAL sha256)
      set(ok FALSE)
    endif()
  endif()
  set(${out_ok} ${ok} PARENT_SCOPE)
endfunction()

# Downloads `url` to `archive` unless a verified copy is there; records or checks the hash.
function(_orbgpu_fetch_archive url archive sha256 size)
  set(record "${archive}.sha256")
  set(hash_source "SHA256 argument")
  if(NOT sha256 AND EXISTS "${record}")
    file(READ "${record}" recorded)
    string(REGEX MATCH "^[0-9a-fA-F]+" sha256 "${recorded}")
    set(hash_source "hash recorded in ${record}")
  endif()
  string(TOLOWER "${sha256}" sha256)

  if(EXISTS "${archive}")
    _orbgpu_archive_matches("${archive}" "${sha256}" "${size}" ok)
    if(ok)
      return()
    endif()
    message(STATUS "orbgpu_dataset: ${archive} does not match its size/hash, downloading again")
    file(REMOVE "${archive}")
  endif()

  get_filename_component(download_dir "${archive}" DIRECTORY)
  file(MAKE_DIRECTORY "${download_dir}")
  set(partial "${archive}.part")
  set(hash_args)
  if(sha256)
    set(hash_args EXPECTED_HASH SHA256=${sha256})
  endif()
  message(STATUS "orbgpu_dataset: downloading ${url}")
  file(DOWNLOAD "${url}" "${partial}" STATUS status TLS_VERIFY ON ${hash_args})
  list(GET status 0 code)
  if(NOT code EQUAL 0)
    list(GET status 1 reason)
    file(REMOVE "${partial}")
    message(FATAL_ERROR "orbgpu_dataset: download of ${url} failed: ${reason} (${code})")
  endif()
  # file(DOWNLOAD) verified EXPECTED_HASH; check again so every failure reads the same.
  _orbgpu_archive_matches("${partial}" "${sha256}" "" hash_ok)
  if(NOT hash_ok)
    file(SHA256 "${partial}" actual_hash)
    file(REMOVE "${partial}")
    message(FATAL_ERROR "orbgpu_dataset: SHA-256 mismatch for ${url}: expected ${sha256} "
                        "(${hash_source}), got ${actual_hash}")
  endif()
  if(size)
    file(SIZE "${partial}" actual_size)
    if(NOT actual_size EQUAL size)
      file(REMOVE "${partial}")
      message(FATAL_ERROR "orbgpu_dataset: size mismatch for ${url}: expected ${size} bytes, "
                          "got ${actual_size}")
    endif()
  endif()
  file(RENAME "${partial}" "${archive}")
  if(NOT sha256)
    file(SHA256 "${archive}" actual_hash)
    get_filename_component(archive_name "${archive}" NAME)
    file(WRITE "${record}" "${actual_hash}  ${archive_name}\n")
    message(STATUS "orbgpu_dataset: recorded SHA-256 ${actual_hash} in ${record}")
  endif()
endfunction()

function(orbgpu_dataset kind)
  set(name "")
  set(first_keyword 1)
  if(ARGC GREATER 1 AND NOT ARGV1 MATCHES
     "^(DESTINATION|URL|SHA256|SIZE|DOWNLOAD_DIR|RESOLUTION|TARGET|RESULT_VARIABLE)$")
    set(name "${ARGV1}")
    set(first_keyword 2)
  endif()
  cmake_parse_arguments(PARSE_ARGV ${first_keyword} ARG ""
    "DESTINATION;URL;SHA256;SIZE;DOWNLOAD_DIR;RESOLUTION;TARGET;RESULT_VARIABLE" "")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "orbgpu_dataset(${kind} ${name}): unexpected arguments "
                        "'${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  if(NOT ARG_DESTINATION)
    message(FATAL_ERROR "orbgpu_dataset(${kind} ${name}): DESTINATION is required")
  endif()
  if(NOT ARG_RESOLUTION)
    set(ARG_RESOLUTION 512)
  endif()
  if(ARG_SHA256 AND NOT ARG_SHA256 MATCHES "^[0-9a-fA-F]+$")
    message(FATAL_ERROR "orbgpu_dataset: SHA256 must be a hexadecimal hash, got '${ARG_SHA256}'")
  endif()
  if(ARG_SIZE AND NOT ARG_SIZE MATCHES "^[0-9]+$")
    message(FATAL_ERROR "orbgpu_dataset: SIZE must be a byte count, got '${ARG_SIZE}'")
  endif()
  get_filename_component(destination "${ARG_DESTINATION}" ABSOLUTE)
  _orbgpu_dataset_source("${kind}" "${name}" "${ARG_RESOLUTION}" official_url subdir)
  set(url "${official_url}")
  if(ARG_URL)
    set(url "${ARG_URL}")
  endif()
  set(root "${destination}")
  if(subdir)
    set(root "${destination}/${subdir}")
  endif()
  if(ARG_RESULT_VARIABLE)
    set(${ARG_RESULT_VARIABLE} "${root}" PARENT_SCOPE)
  endif()

  if(ARG_TARGET)
    # Deferred: the target re-runs this file in script mode (see the end of the file).
    add_custom_target(${ARG_TARGET}
      COMMAND ${CMAKE_COMMAND}
        "-DORBGPU_DATASET_KIND=${kind}" "-DORBGPU_DATASET_NAME=${name}"
        "-DORBGPU_DATASET_DESTINATION=${destination}" "-DORBGPU_DATASET_URL=${url}"
        "-DORBGPU_DATASET_SHA256=${ARG_SHA256}" "-DORBGPU_DATASET_SIZE=${ARG_SIZE}"
        "-DORBGPU_DATASET_DOWNLOAD_DIR=${ARG_DOWNLOAD_DIR}"
        "-DORBGPU_DATASET_RESOLUTION=${ARG_RESOLUTION}"
        -P "${CMAKE_CURRENT_FUNCTION_LIST_FILE}"
      COMMENT "Fetching dataset ${kind} ${name} into ${destination}"
      VERBATIM)
    return()
  endif()

  set(download_dir "${destination}/.downloads")
  if(ARG_DOWNLOAD_DIR)
    get_filename_component(download_dir "${ARG_DOWNLOAD_DIR}" ABSOLUTE)
  endif()
  string(REGEX REPLACE "[?#].*$" "" url_path "${url}")
  get_filename_component(archive_name "${url_path}" NAME)
  if(NOT archive_name)
    message(FATAL_ERROR "orbgpu_dataset: cannot derive an archive name from '${url}'")
  endif()
  set(archive "${download_dir}/${archive_name}")
  _orbgpu_fetch_archive("${url}" "${archive}" "${ARG_SHA256}" "${ARG_SIZE}")

  # Unpack once per archive content; the stamp holds the hash of what was unpacked.
  file(SHA256 "${archive}" archive_hash)
  set(stamp "${download_dir}/${archive_name}.unpacked")
  if(EXISTS "${stamp}")
    file(READ "${stamp}" unpacked_hash)
    string(STRIP "${unpacked_hash}" unpacked_hash)
    if(unpacked_hash STREQUAL archive_hash AND EXISTS "${root}")
      message(STATUS "orbgpu_dataset: ${kind} ${name} is ready in ${root}")
      return()
    endif()
  endif()
  message(STATUS "orbgpu_dataset: unpacking ${archive_name} into ${root}")
  file(MAKE_DIRECTORY "${root}")
  file(ARCHIVE_EXTRACT INPUT "${archive}" DESTINATION "${root}")
  file(WRITE "${stamp}" "${archive_hash}\n")
endfunction()

function(orbgpu_synthetic_dataset)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "NO_BLUR;ALL"
    "NAME;DESTINATION;DURATION;SEED;PRESET;CAMERAS;WIDTH;HEIGHT;NOISE" "")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "orbgpu_synthetic_dataset: unexpected arguments "
                        "'${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  foreach(required NAME DESTINATION DURATION SEED PRESET)
    if(NOT DEFINED ARG_${required} OR ARG_${required} STREQUAL "")
      message(FATAL_ERROR "orbgpu_synthetic_dataset: ${required} is required")
    endif()
  endforeach()
  if(NOT TARGET orbgpu-synth)
    message(FATAL_ERROR "orbgpu_synthetic_dataset(${ARG_NAME}): the orbgpu-synth tool is not "
                        "part of this build (enable ORBGPU_BUILD_TOOLS)")
  endif()
  get_filename_component(destination "${ARG_DESTINATION}" ABSOLUTE)
  set(arguments --out "${destination}" --duration ${ARG_DURATION} --seed ${ARG_SEED}
                --preset ${ARG_PRESET} --overwrite)
  foreach(option CAMERAS WIDTH HEIGHT NOISE)
    if(DEFINED ARG_${option})
      string(TOLOWER "${option}" flag)
      list(APPEND arguments --${flag} ${ARG_${option}})
    endif()
  endforeach()
  if(ARG_NO_BLUR)
    list(APPEND arguments --no-blur)
  endif()
  set(marker "${destination}/mav0/cam0/data.csv")
  add_custom_command(OUTPUT "${marker}"
    COMMAND orbgpu-synth ${arguments}
    DEPENDS orbgpu-synth
    COMMENT "Generating synthetic sequence ${ARG_NAME} in ${destination}"
    VERBATIM)
  set(all)
  if(ARG_ALL)
    set(all ALL)
  endif()
  add_custom_target(${ARG_NAME} ${all} DEPENDS "${marker}")
endfunction()

# Script mode, used by the targets of orbgpu_dataset(... TARGET ...).
if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE AND DEFINED ORBGPU_DATASET_KIND)
  set(_orbgpu_args ${ORBGPU_DATASET_KIND})
  if(ORBGPU_DATASET_NAME)
    list(APPEND _orbgpu_args ${ORBGPU_DATASET_NAME})
  endif()
  list(APPEND _orbgpu_args DESTINATION "${ORBGPU_DATASET_DESTINATION}")
  foreach(_orbgpu_key URL SHA256 SIZE DOWNLOAD_DIR RESOLUTION)
    if(ORBGPU_DATASET_${_orbgpu_key})
      list(APPEND _orbgpu_args ${_orbgpu_key} "${ORBGPU_DATASET_${_orbgpu_key}}")
    endif()
  endforeach()
  orbgpu_dataset(${_orbgpu_args})
endif()
