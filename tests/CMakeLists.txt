include(GoogleTest)

# Test support: finding and decoding ../shared/reference (tests skip with a message without it).
add_library(swath_test_support INTERFACE)
target_include_directories(swath_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(swath_test_support INTERFACE nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(swath_test_support INTERFACE
  SWATH_SHARED_DIR="${SWATH_SHARED_DIR}"
  SWATH_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")

# One gtest executable per layer, mirroring the source tree (tests/<layer>/<part>/...; the
# workloads of swath bench and swath check under tests/bench/workloads).
foreach(layer kernels io engine workloads)
  set(layer_dir ${layer})
  if(layer STREQUAL "workloads")
    set(layer_dir bench/workloads)
  endif()
  file(GLOB_RECURSE layer_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer_dir}/*.cpp")
  list(FILTER layer_tests EXCLUDE REGEX "_soak_test\\.cpp$")
  if(NOT layer_tests)
    continue()
  endif()
  add_executable(swath_${layer}_tests ${layer_tests})
  target_link_libraries(swath_${layer}_tests PRIVATE swath::${layer} swath_test_support
                        GTest::gtest_main GTest::gmock)
  swath_set_warnings(swath_${layer}_tests)
  gtest_discover_tests(swath_${layer}_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${layer})
endforeach()
# The engine's tests reach its private headers (the line-scan projector) by their part's name,
# the kernels' tests theirs (the thread memo).
target_include_directories(swath_engine_tests PRIVATE ${CMAKE_SOURCE_DIR}/engine/src)
target_include_directories(swath_kernels_tests PRIVATE ${CMAKE_SOURCE_DIR}/kernels/src)
# In-process soaks (memory across repeated runs): their own executable, the label `soak`.
file(GLOB_RECURSE soak_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/engine/*_soak_test.cpp")
add_executable(swath_soak_tests ${soak_tests})
target_link_libraries(swath_soak_tests PRIVATE swath::engine swath_test_support GTest::gtest_main)
swath_set_warnings(swath_soak_tests)
gtest_discover_tests(swath_soak_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS soak TIMEOUT 300)

# kernels/ may see only the standard library, Eigen and Highway.
get_target_property(hwy_include_dirs hwy::hwy INTERFACE_INCLUDE_DIRECTORIES)
if(NOT hwy_include_dirs)
  set(hwy_include_dirs /usr/include)
endif()
list(GET hwy_include_dirs 0 hwy_include_dir)
add_test(NAME layering.kernels_only_std_eigen_highway
  COMMAND ${CMAKE_COMMAND}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DKERNELS_DIR=${CMAKE_SOURCE_DIR}/kernels
    -DEIGEN_DIR=${EIGEN3_INCLUDE_DIR}
    -DHWY_DIR=${hwy_include_dir}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_kernels_layering.cmake)
set_tests_properties(layering.kernels_only_std_eigen_highway PROPERTIES LABELS layering)

# cmake --install, then a separate project builds and runs against the installed package.
add_test(NAME install.find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_install.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES LABELS install TIMEOUT 600)
add_subdirectory(fuzz)

# Real runs of the swath program signalled at several moments, on full and read-only disks, and
# a bounded soak of random runs (tests/engine/cli): each script checks what is left behind.
set(cli_scripts ${CMAKE_CURRENT_SOURCE_DIR}/engine/cli)
add_test(NAME cli.interrupted_runs_leave_nothing
         COMMAND bash ${cli_scripts}/interrupt_runs.sh $<TARGET_FILE:swath>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupt)
# Its runs over a 6144^2 DEM take minutes each in a sanitized Debug build, not seconds.
if(SWATH_SANITIZE)
  set(interrupt_timeout 3600)
  set(interrupt_wait 900)
else()
  set(interrupt_timeout 300)
  set(interrupt_wait 60)
endif()
set_tests_properties(cli.interrupted_runs_leave_nothing PROPERTIES LABELS "cli;signals"
                     TIMEOUT ${interrupt_timeout} ENVIRONMENT SWATH_INTERRUPT_WAIT=${interrupt_wait})
add_test(NAME cli.full_and_read_only_disks
         COMMAND bash ${cli_scripts}/full_disk.sh $<TARGET_FILE:swath>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_full_disk)
set_tests_properties(cli.full_and_read_only_disks PROPERTIES LABELS cli SKIP_RETURN_CODE 77
                     TIMEOUT 120)
# The rename moment, made deterministic: a test-only LD_PRELOAD library sends the signal from
# inside rename(2). Not instrumented, so that it loads ahead of a sanitizer's runtime.
add_library(swath_signal_at_rename MODULE preload/signal_at_rename.cpp)
target_link_libraries(swath_signal_at_rename PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(swath_signal_at_rename PRIVATE -fno-sanitize=all)
target_link_options(swath_signal_at_rename PRIVATE -fno-sanitize=all)
swath_set_warnings(swath_signal_at_rename)
add_test(NAME cli.signal_at_rename
         COMMAND bash ${cli_scripts}/signal_at_rename.sh $<TARGET_FILE:swath>
                 $<TARGET_FILE:swath_signal_at_rename> ${CMAKE_CURRENT_BINARY_DIR}/cli_rename)
set_tests_properties(cli.signal_at_rename PROPERTIES LABELS "cli;signals" TIMEOUT 300)
# Inputs truncated or removed while they are read, from inside the reads (LD_PRELOAD again).
add_library(swath_cut_while_reading MODULE preload/cut_while_reading.cpp)
target_link_libraries(swath_cut_while_reading PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(swath_cut_while_reading PRIVATE -fno-sanitize=all)
target_link_options(swath_cut_while_reading PRIVATE -fno-sanitize=all)
swath_set_warnings(swath_cut_while_reading)
add_test(NAME cli.inputs_cut_while_read
         COMMAND bash ${cli_scripts}/cut_while_reading.sh $<TARGET_FILE:swath>
                 $<TARGET_FILE:swath_cut_while_reading> ${CMAKE_CURRENT_BINARY_DIR}/cli_cut)
set_tests_properties(cli.inputs_cut_while_read PROPERTIES LABELS cli TIMEOUT 300)
set(SWATH_SOAK_SECONDS 90 CACHE STRING "How long the soak ctest runs random commands (s)")
add_test(NAME soak.random_runs_and_interruptions
         COMMAND bash ${cli_scripts}/soak.sh $<TARGET_FILE:swath>
                 ${CMAKE_CURRENT_BINARY_DIR}/soak ${SWATH_SOAK_SECONDS})
set_tests_properties(soak.random_runs_and_interruptions PROPERTIES LABELS soak TIMEOUT 240)

# The swath program as a user runs it: exit codes and the lines they read.
function(swath_cli_test name regex)
  add_test(NAME cli.${name} COMMAND swath ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
function(swath_cli_failure name regex)
  string(REPLACE ";" "|" args "${ARGN}")
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:swath>
           "-DEXPECT=${regex}" "-DARGS=${args}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_failure.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()
swath_cli_test(help "Subcommands:.*info.*check.*bench" --help)
# Errors quoting arguments that hold newlines, DEL or escape bytes are still one line.
add_test(NAME cli.errors_are_one_line
         COMMAND bash ${cli_scripts}/errors_are_one_line.sh $<TARGET_FILE:swath>
                 ${CMAKE_CURRENT_BINARY_DIR}/errors_are_one_line)
set_tests_properties(cli.errors_are_one_line PROPERTIES LABELS cli
                     PASS_REGULAR_EXPRESSION "every error was one printable line")
swath_cli_test(check "every check passed" check --grid 50 --threads 2)
swath_cli_test(bench_json "focal_from_pixel" bench --points 2000 --repetitions 1 --filter focal
               --json ${CMAKE_CURRENT_BINARY_DIR}/bench_cli.json)
swath_cli_test(bench_dem2image "dem2image/linescan .*dem2image/frame" bench --points 10000
               --repetitions 1 --filter dem2image)
# The SIMD target: printed by --version and bench, forced by SWATH_SIMD, refused when unknown.
swath_cli_test(version_simd "swath 0.1.0.*SIMD: (avx512|avx2|sse4|baseline)" --version)
swath_cli_test(simd_forced_baseline "SIMD: baseline" --version)
set_tests_properties(cli.simd_forced_baseline PROPERTIES ENVIRONMENT SWATH_SIMD=baseline)
swath_cli_test(bench_simd "SIMD baseline" bench --points 2000 --repetitions 1 --filter jitter)
set_tests_properties(cli.bench_simd PROPERTIES ENVIRONMENT SWATH_SIMD=baseline)
swath_cli_failure(bench_reference_missing "--reference: cannot open /no/such/ref.json" bench
                  --points 10 --reference /no/such/ref.json)
swath_cli_failure(simd_unknown "SWATH_SIMD=avx9: unknown SIMD target 'avx9'" --version)
set_tests_properties(cli.simd_unknown PROPERTIES ENVIRONMENT SWATH_SIMD=avx9)
swath_cli_failure(info_missing_file "cannot open /no/such/isd.json" info /no/such/isd.json)
swath_cli_failure(check_bad_grid "--grid: Value 1 not in range" check --grid 1)
swath_cli_failure(unknown_command "bogus" bogus)
if(EXISTS "${SWATH_SHARED_DIR}/isds/ctx_isd.json")
  swath_cli_test(info_ctx "line scanner" info ${SWATH_SHARED_DIR}/isds/ctx_isd.json)
  swath_cli_failure(info_not_an_isd "is not an ISD" info ${SWATH_SHARED_DIR}/isds/hello.json)
endif()
if(EXISTS "${SWATH_SHARED_DIR}/isds/ctx_isd.json")
  set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
  file(MAKE_DIRECTORY ${cli_dir})
  file(WRITE ${cli_dir}/pixels.csv "line,sample\n0.5,0.5\n200,2528\n399.5,5055.5\n")
  file(WRITE ${cli_dir}/pixels_bad.csv "line,sample,height\n0.5,0.5,0\n200,oops,0\n")
  set(ctx ${SWATH_SHARED_DIR}/isds/ctx_isd.json)
  swath_cli_test(camtest_ctx "round trip +max [0-9.e+-]+ px.*ok \\(tolerance" camtest ${ctx} --step 64)
  swath_cli_test(image2ground_ctx "3 points, 3 ok" image2ground ${ctx} --in ${cli_dir}/pixels.csv
                 --out ${cli_dir}/ground.csv --height 100)
  set_tests_properties(cli.image2ground_ctx PROPERTIES FIXTURES_SETUP ctx_ground)
  swath_cli_test(ground2image_ctx "3 points, 3 ok" ground2image ${ctx} --in ${cli_dir}/ground.csv
                 --out ${cli_dir}/pixels_back.csv)
  set_tests_properties(cli.ground2image_ctx PROPERTIES FIXTURES_REQUIRED ctx_ground)
  swath_cli_failure(image2ground_bad_row "row 2, column \"sample\"" image2ground ${ctx}
                    --in ${cli_dir}/pixels_bad.csv --out ${cli_dir}/never.csv)
  swath_cli_failure(image2ground_bad_output "cannot write" image2ground ${ctx}
                    --in ${cli_dir}/pixels.csv --out ${cli_dir}/no/such/dir/out.csv)
  swath_cli_test(camtest_sar "SAR, 64576 lines x 2367 samples.*ok \\(tolerance" camtest
                 ${SWATH_SHARED_DIR}/isds/orbitalSar.json --step 1024)
  # A failure says why: a camera looking away from the Moon; jitter that steps line by line
  # (two pixels see some points, none sees others).
  swath_cli_test(camtest_no_ground "0 ok, 7575 without ground.*FAILED.*no pixel of the grid sees"
                 camtest ${SWATH_SHARED_DIR}/isds/lohighcamera_isd.json)
  swath_cli_test(camtest_jitter_steps
                 "elsewhere +[0-9]+ points came back at another pixel.*FAILED.*came back to no pixel"
                 camtest ${SWATH_SHARED_DIR}/isds/jitterFramer.json)
  swath_cli_test(info_projected "swath model +ready \\(projected image\\)" info
                 ${SWATH_SHARED_DIR}/isds/marsLineScanProj.json)
  # Push frame (issue 14): THEMIS VIS (flipped framelets), LRO WAC (summing 4).
  set(themis ${SWATH_SHARED_DIR}/isds/themisvis_isd.json)
  set(wac ${SWATH_SHARED_DIR}/isds/lrolrocwac_isd.json)
  swath_cli_test(info_themis "framelets +192 lines each.*flipped.*swath model +ready \\(push frame\\)"
                 info ${themis})
  swath_cli_test(camtest_themis "push frame, 3648 lines x 1024 samples.*ok \\(tolerance" camtest
                 ${themis} --step 128)
  file(WRITE ${cli_dir}/wac_pixels.csv "line,sample\n0.5,0.5\n500.25,64\n1039.5,127.5\n")
  swath_cli_test(image2ground_wac "3 points, 3 ok" image2ground ${wac}
                 --in ${cli_dir}/wac_pixels.csv --out ${cli_dir}/wac_ground.csv --height 100)
  set_tests_properties(cli.image2ground_wac PROPERTIES FIXTURES_SETUP wac_ground)
  swath_cli_test(ground2image_wac "3 points, 3 ok" ground2image ${wac}
                 --in ${cli_dir}/wac_ground.csv --out ${cli_dir}/wac_pixels_back.csv)
  set_tests_properties(cli.ground2image_wac PROPERTIES FIXTURES_REQUIRED wac_ground)
  # What no model needs is read leniently, with a warning (issue 14): CTX with null pointing
  # rates and its scan run backwards in time.
  file(READ ${ctx} ctx_text)
  string(JSON ctx_text SET "${ctx_text}" instrument_pointing angular_velocities "null")
  string(JSON rate GET "${ctx_text}" line_scan_rate 0 2)
  string(JSON ctx_text SET "${ctx_text}" line_scan_rate 0 2 "-${rate}")
  file(WRITE ${cli_dir}/ctx_lenient.json "${ctx_text}")
  swath_cli_test(info_lenient
                 "swath warnings 2.*line_scan_rate/0/2: negative.*angular_velocities: ignored \\(null.*ready \\(line scanner\\)"
                 info ${cli_dir}/ctx_lenient.json)
  # An ISD's strings holding control characters print escaped, one line a field.
  file(READ ${ctx} ctx_text)
  string(JSON ctx_text SET "${ctx_text}" name_sensor "\"CONTEXT\\nCAMERA\\u001b[2J\"")
  file(WRITE ${cli_dir}/ctx_control_characters.json "${ctx_text}")
  swath_cli_test(info_escapes_strings "sensor +CONTEXT\\\\nCAMERA\\\\u001b\\[2J on "
                 info ${cli_dir}/ctx_control_characters.json)
endif()

# swath dem2image on CTX: a flat 64 x 64 DEM 100 m above the ISD's ellipsoid around the image
# centre (equirectangular on the ISD's radii; 50 m pixels, 3.2 km square: the image's 2.4 km
# along the track leaves rows unseen), made by gdal_create; the errors of section 1 of issue 7,
# after which the failure folder must hold nothing.
find_program(SWATH_GDAL_CREATE gdal_create)
if(EXISTS "${SWATH_SHARED_DIR}/isds/ctx_isd.json" AND SWATH_GDAL_CREATE)
  set(d2i_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_dem2image)
  set(d2i_fail ${d2i_dir}/failures)
  file(MAKE_DIRECTORY ${d2i_dir} ${d2i_fail})
  set(ctx ${SWATH_SHARED_DIR}/isds/ctx_isd.json)
  set(d2i_grid -outsize 64 64 -bands 1 -burn 100 -ot Float32
      -a_ullr -10134808.5 -4752636.7 -10131608.5 -4755836.7)
  add_test(NAME cli.dem2image_setup COMMAND ${SWATH_GDAL_CREATE} -q -of GTiff ${d2i_grid}
           -a_srs "+proj=eqc +a=3396190 +b=3376200 +units=m +no_defs" ${d2i_dir}/dem.tif)
  add_test(NAME cli.dem2image_setup_no_srs COMMAND ${SWATH_GDAL_CREATE} -q -of GTiff ${d2i_grid}
           ${d2i_dir}/no_srs.tif)
  set_tests_properties(cli.dem2image_setup cli.dem2image_setup_no_srs PROPERTIES
                       LABELS cli FIXTURES_SETUP dem2image_dems)
  swath_cli_test(dem2image_ctx
                 "dem2image: 4096 pixels, [1-9][0-9]* valid; nodata: 0 DEM nodata, [1-9][0-9]* outside the image \\([0-9]* in blocks it does not see, not solved\\), 0 without.*preview: "
                 dem2image ${ctx} ${d2i_dir}/dem.tif ${d2i_dir}/lut.tif --threads 2
                 --preview ${d2i_dir}/lut.png)
  swath_cli_test(dem2image_float32 "dem2image: 4096 pixels, [1-9][0-9]* valid"
                 dem2image ${ctx} ${d2i_dir}/dem.tif ${d2i_dir}/lut32.tif --type Float32
                 --nodata -1 --threads 1)
  swath_cli_test(dem2image_help "line and sample.*--type.*--nodata.*--threads.*--preview"
                 dem2image --help)
  swath_cli_failure(dem2image_no_srs "no_srs.tif has no spatial reference system"
                    dem2image ${ctx} ${d2i_dir}/no_srs.tif ${d2i_fail}/lut.tif)
  swath_cli_failure(dem2image_missing_dem "cannot open /no/such/dem.tif"
                    dem2image ${ctx} /no/such/dem.tif ${d2i_fail}/lut.tif)
  swath_cli_failure(dem2image_not_an_isd "hello.json"
                    dem2image ${SWATH_SHARED_DIR}/isds/hello.json ${d2i_dir}/dem.tif
                    ${d2i_fail}/lut.tif)
  swath_cli_failure(dem2image_bad_output "cannot write ${d2i_fail}/no/such/dir/lut.tif"
                    dem2image ${ctx} ${d2i_dir}/dem.tif ${d2i_fail}/no/such/dir/lut.tif)
  swath_cli_failure(dem2image_bad_type "--type: Float16 not in"
                    dem2image ${ctx} ${d2i_dir}/dem.tif ${d2i_fail}/lut.tif --type Float16)
  set(d2i_failures cli.dem2image_no_srs cli.dem2image_missing_dem cli.dem2image_not_an_isd
      cli.dem2image_bad_output cli.dem2image_bad_type)
  set_tests_properties(cli.dem2image_ctx cli.dem2image_float32 ${d2i_failures} PROPERTIES
                       FIXTURES_REQUIRED dem2image_dems)
  add_test(NAME cli.dem2image_failures_leave_nothing
           COMMAND sh -c "test -z \"$(ls -A ${d2i_fail})\" || { ls -A ${d2i_fail}; exit 1; }")
  set_tests_properties(cli.dem2image_failures_leave_nothing PROPERTIES LABELS cli
                       DEPENDS "${d2i_failures}")
endif()

# swath synth: a small scene and its summary; refused output folders and options, which leave
# nothing behind.
set(synth_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_synth)
file(MAKE_DIRECTORY ${synth_dir})
file(WRITE ${synth_dir}/a_file "not a folder\n")
swath_cli_test(synth_small
  "linescan.json .*frame.json .*dem.tif .*shaded_relief.tif .*linescan_image.tif .*frame_image.tif .*line scanner +centre 137.40000 E -4.60000 N.*GSD 20"
  synth ${synth_dir}/scene --size 32 --seed 3 --threads 2 --preview ${synth_dir}/scene.png)
swath_cli_test(synth_help "OUTDIR.*--seed.*--size.*--threads.*--preview" synth --help)
swath_cli_failure(synth_outdir_is_a_file "a_file: exists and is not a folder" synth
                  ${synth_dir}/a_file --size 32)
swath_cli_failure(synth_bad_size "--size: Value 8 not in range" synth ${synth_dir}/never --size 8)
swath_cli_failure(synth_bad_creation_option "cannot write .*never/" synth ${synth_dir}/never
                  --size 32 -co COMPRESS=NO_SUCH_CODEC)
set_tests_properties(cli.synth_bad_creation_option PROPERTIES FIXTURES_SETUP synth_failed)
# ... and the folder that run was to create is not there (cat fails on a missing folder's file).
add_test(NAME cli.synth_failure_left_nothing
         COMMAND ${CMAKE_COMMAND} -E cat ${synth_dir}/never/linescan.json)
set_tests_properties(cli.synth_failure_left_nothing PROPERTIES LABELS cli WILL_FAIL TRUE
                     FIXTURES_REQUIRED synth_failed)

# The rotation batch kernel is vectorised by g++ (its -fopt-info-vec report); the affine ones are
# explicit SIMD lanes now (kernels/src/simd, tested under every target by SimdTarget.*).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME vectorise.affine_kernels
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DKERNELS_DIR=${CMAKE_SOURCE_DIR}/kernels
      -DEIGEN_DIR=${EIGEN3_INCLUDE_DIR} "-DSOURCES=rotate_batch.cpp"
      -DEXPECT=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_vectorised.cmake)
  set_tests_properties(vectorise.affine_kernels PROPERTIES LABELS vectorise)
endif()

# swath ortho on ctx_isd.json: an image of the ISD's size and a flat geographic DEM over its
# footprint (80 S, 171 W), both made by gdal_create; then every bad input of the command, each
# leaving nothing under its output name.
find_program(GDAL_CREATE_PROGRAM gdal_create)
if(EXISTS "${SWATH_SHARED_DIR}/isds/ctx_isd.json" AND GDAL_CREATE_PROGRAM)
  set(ortho_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_ortho)
  file(MAKE_DIRECTORY ${ortho_dir})
  set(ctx ${SWATH_SHARED_DIR}/isds/ctx_isd.json)
  set(ortho_inputs
    "image|-outsize|5056|400|-ot|Byte|-burn|100"
    "image_small|-outsize|100|100|-ot|Byte"
    "dem|-outsize|200|100|-ot|Float32|-burn|0|-a_srs|IAU_2015:49900|-a_ullr|-172.5|-79.93|-169.4|-80.25"
    "dem_nosrs|-outsize|20|10|-ot|Float32")
  foreach(input IN LISTS ortho_inputs)
    string(REPLACE "|" ";" args "${input}")
    list(POP_FRONT args name)
    add_test(NAME cli.ortho_input_${name}
             COMMAND ${GDAL_CREATE_PROGRAM} -q -of GTiff -bands 1 ${args} ${ortho_dir}/${name}.tif)
    set_tests_properties(cli.ortho_input_${name} PROPERTIES LABELS cli FIXTURES_SETUP ortho_inputs)
  endforeach()
  swath_cli_test(ortho_ctx "ortho: 200 x 100 pixels, [1-9][0-9]* valid .*wrote.*preview: " ortho
                 ${ctx} ${ortho_dir}/image.tif ${ortho_dir}/dem.tif ${ortho_dir}/ortho.tif --threads 2
                 --preview ${ortho_dir}/ortho.png)
  swath_cli_test(ortho_ctx_polar "ortho: [0-9]+ x [0-9]+ pixels, [1-9][0-9]* valid \\(.*cubic"
                 ortho ${ctx} ${ortho_dir}/image.tif ${ortho_dir}/dem.tif ${ortho_dir}/ortho_polar.tif
                 --t_srs IAU_2015:49935 --tr 100 -r cubic --nodata -1)
  set(ortho_good ${ctx} ${ortho_dir}/image.tif ${ortho_dir}/dem.tif)
  swath_cli_failure(ortho_missing_image "cannot open .*no_such_image.tif" ortho ${ctx}
                    ${ortho_dir}/no_such_image.tif ${ortho_dir}/dem.tif ${ortho_dir}/never.tif)
  swath_cli_failure(ortho_missing_dem "cannot open .*no_such_dem.tif" ortho ${ctx}
                    ${ortho_dir}/image.tif ${ortho_dir}/no_such_dem.tif ${ortho_dir}/never.tif)
  swath_cli_failure(ortho_dem_without_srs "dem_nosrs.tif has no spatial reference" ortho ${ctx}
                    ${ortho_dir}/image.tif ${ortho_dir}/dem_nosrs.tif ${ortho_dir}/never.tif)
  swath_cli_failure(ortho_image_size
                    "image_small.tif: it is 100 lines x 100 samples, .*ctx_isd.json describes 400 lines x 5056 samples"
                    ortho ${ctx} ${ortho_dir}/image_small.tif ${ortho_dir}/dem.tif ${ortho_dir}/never.tif)
  swath_cli_failure(ortho_bad_t_srs "--t_srs: .*bogus:123" ortho ${ortho_good}
                    ${ortho_dir}/never.tif --t_srs bogus:123)
  swath_cli_failure(ortho_other_body "--t_srs: no transformation .*Moon" ortho ${ortho_good}
                    ${ortho_dir}/never.tif --t_srs IAU_2015:30100)
  swath_cli_failure(ortho_bad_method "-r: lanczos not in" ortho ${ortho_good}
                    ${ortho_dir}/never.tif -r lanczos)
  swath_cli_failure(ortho_bad_tr "--tr: '-5' is not a positive number" ortho ${ortho_good}
                    ${ortho_dir}/never.tif --tr -5)
  set(ortho_failures ortho_missing_image ortho_missing_dem ortho_dem_without_srs ortho_image_size
      ortho_bad_t_srs ortho_other_body ortho_bad_method ortho_bad_tr)
  foreach(t IN LISTS ortho_failures ITEMS ortho_ctx ortho_ctx_polar)
    set_tests_properties(cli.${t} PROPERTIES FIXTURES_REQUIRED ortho_inputs)
  endforeach()
  # None of the failures left never.tif, or a temporary file of it.
  file(WRITE ${ortho_dir}/nothing_left.cmake
       "file(GLOB left \"${ortho_dir}/*never*\" \"${ortho_dir}/.*never*\")\n"
       "if(left)\n  message(FATAL_ERROR \"left behind: \${left}\")\nendif()\n")
  add_test(NAME cli.ortho_failures_leave_nothing COMMAND ${CMAKE_COMMAND} -P ${ortho_dir}/nothing_left.cmake)
  list(TRANSFORM ortho_failures PREPEND cli.)
  set_tests_properties(cli.ortho_failures_leave_nothing PROPERTIES LABELS cli DEPENDS "${ortho_failures}")
endif()

# The main job through the command line, as scripts/demo runs it: synth makes a small scene,
# then dem2image, ortho-grid (and GDAL's own gdalwarp -geoloc on its VRT) and ortho run on it;
# then ortho-grid's bad inputs, each with its message, none leaving a file behind.
set(chain_dir ${CMAKE_CURRENT_BINARY_DIR}/cli/chain)
set(chain_scene ${chain_dir}/scene)
file(REMOVE_RECURSE ${chain_dir})
file(MAKE_DIRECTORY ${chain_dir})
swath_cli_test(chain_synth "swath synth: .*linescan.json.*frame_image.tif" synth ${chain_scene} --size 96 --seed 3)
set_tests_properties(cli.chain_synth PROPERTIES FIXTURES_SETUP chain_scene)
swath_cli_test(chain_dem2image "dem2image: [0-9]+ pixels, [1-9][0-9]* valid.*preview: "
               dem2image ${chain_scene}/linescan.json ${chain_scene}/dem.tif ${chain_dir}/lut.tif
               --threads 2 --preview ${chain_dir}/lut.png)
swath_cli_test(chain_ortho_grid "ortho-grid: 96 x 96 points .* on the DEM.*geoloc.vrt"
               ortho-grid ${chain_scene}/linescan.json ${chain_dir}/geoloc.tif
               --dem ${chain_scene}/dem.tif --image ${chain_scene}/linescan_image.tif)
set_tests_properties(cli.chain_ortho_grid PROPERTIES FIXTURES_SETUP chain_geoloc)
swath_cli_test(chain_ortho "ortho: [0-9]+ x [0-9]+ pixels, [1-9][0-9]* valid.*preview: "
               ortho ${chain_scene}/frame.json ${chain_scene}/frame_image.tif ${chain_scene}/dem.tif
               ${chain_dir}/ortho.tif -r cubic --co COMPRESS=LZW --preview ${chain_dir}/ortho.png)
swath_cli_test(chain_ortho_near "ortho: [0-9]+ x [0-9]+ pixels, [1-9][0-9]* valid .*near"
               ortho ${chain_scene}/linescan.json ${chain_scene}/linescan_image.tif
               ${chain_scene}/dem.tif ${chain_dir}/ortho_near.tif -r near --threads 1)
# The bounded-error mode: the summary names it and the largest error its checks measured.
swath_cli_test(chain_dem2image_approx
               "dem2image: [0-9]+ pixels, [1-9][0-9]* valid.*approximate \\(--error-threshold 0.05 px: [1-9][0-9]* pixels interpolated, largest error checked [0-9.e-]+ px\\)"
               dem2image ${chain_scene}/linescan.json ${chain_scene}/dem.tif
               ${chain_dir}/lut_approx.tif --error-threshold 0.05 --cache 64)
swath_cli_test(chain_ortho_approx "ortho: .*approximate \\(--error-threshold 0.05 px"
               ortho ${chain_scene}/frame.json ${chain_scene}/frame_image.tif
               ${chain_scene}/dem.tif ${chain_dir}/ortho_approx.tif --error-threshold 0.05)
swath_cli_failure(dem2image_negative_threshold "--error-threshold"
                  dem2image ${chain_scene}/linescan.json ${chain_scene}/dem.tif
                  ${chain_dir}/never.tif --error-threshold -1)
find_program(SWATH_GDALWARP gdalwarp)
if(SWATH_GDALWARP)
  add_test(NAME cli.chain_gdalwarp_geoloc
           COMMAND ${SWATH_GDALWARP} -q -overwrite -geoloc ${chain_dir}/geoloc.vrt
                   ${chain_dir}/gdalwarp.tif)
  set_tests_properties(cli.chain_gdalwarp_geoloc PROPERTIES LABELS cli FIXTURES_REQUIRED chain_geoloc)
endif()
swath_cli_failure(ortho_grid_missing_dem "cannot open ${chain_dir}/no_dem.tif" ortho-grid
                  ${chain_scene}/linescan.json ${chain_dir}/never.tif --dem ${chain_dir}/no_dem.tif)
swath_cli_failure(ortho_grid_dem_and_height "--height excludes --dem|--dem excludes --height"
                  ortho-grid ${chain_scene}/linescan.json ${chain_dir}/never.tif
                  --dem ${chain_scene}/dem.tif --height 10)
swath_cli_failure(ortho_grid_bad_step
                  "--step: '0' is not a positive number \\(see swath ortho-grid --help\\)"
                  ortho-grid ${chain_scene}/linescan.json ${chain_dir}/never.tif --step 0)
swath_cli_failure(ortho_grid_bad_threads
                  "--threads: 'two' is not a number >= 0 \\(see swath ortho-grid --help\\)"
                  ortho-grid ${chain_scene}/linescan.json ${chain_dir}/never.tif --threads two)
swath_cli_failure(ortho_grid_bad_output "cannot write ${chain_dir}/no/such/dir/never.tif" ortho-grid
                  ${chain_scene}/linescan.json ${chain_dir}/no/such/dir/never.tif --step 8)
swath_cli_failure(ortho_grid_bad_creation_option "COMPRESS=NOPE|NOPE" ortho-grid
                  ${chain_scene}/linescan.json ${chain_dir}/never.tif -co COMPRESS=NOPE)
set(chain_failures ortho_grid_missing_dem ortho_grid_dem_and_height ortho_grid_bad_step
    ortho_grid_bad_threads
    ortho_grid_bad_output ortho_grid_bad_creation_option dem2image_negative_threshold)
if(EXISTS "${SWATH_SHARED_DIR}/isds/ctx_isd.json")
  swath_cli_failure(ortho_grid_image_size
                    "frame_image.tif: it is 96 lines x 96 samples, but the ISD describes 400 lines"
                    ortho-grid ${SWATH_SHARED_DIR}/isds/ctx_isd.json ${chain_dir}/never.tif
                    --image ${chain_scene}/frame_image.tif)
  list(APPEND chain_failures ortho_grid_image_size)
endif()
foreach(t IN LISTS chain_failures ITEMS chain_dem2image chain_ortho_grid chain_ortho chain_ortho_near
        chain_dem2image_approx chain_ortho_approx)
  if(TEST cli.${t})
    set_tests_properties(cli.${t} PROPERTIES FIXTURES_REQUIRED chain_scene)
  endif()
endforeach()
# No output may be one of the inputs (every spelling, link and VRT source of it); the inputs stay
# byte for byte what they were.
add_test(NAME cli.outputs_never_overwrite_inputs
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:swath> -DSCENE=${chain_scene}
                 -DWORK=${chain_dir}/untouched
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_inputs_untouched.cmake)
set_tests_properties(cli.outputs_never_overwrite_inputs PROPERTIES LABELS cli
                     FIXTURES_REQUIRED chain_scene)
swath_cli_failure(info_folder "swath: error: ${chain_dir} is a folder, not an ISD file" info ${chain_dir})
swath_cli_failure(dem2image_isd_folder "${chain_dir}: is a directory, not an ISD file" dem2image
                  ${chain_dir} ${chain_scene}/dem.tif ${chain_dir}/never.tif)
set_tests_properties(cli.dem2image_isd_folder PROPERTIES FIXTURES_REQUIRED chain_scene)
list(APPEND chain_failures dem2image_isd_folder)
# Hostile DEMs made from the scene's by gdal_translate: of another body (Earth's WGS 84), in a
# geocentric SRS, cut to half its bytes, and far from the image.
find_program(SWATH_GDAL_TRANSLATE gdal_translate)
if(SWATH_GDAL_TRANSLATE)
  set(hostile ${chain_dir}/hostile)
  add_test(NAME cli.hostile_dems_setup COMMAND sh -c
    "mkdir -p ${hostile} && cd ${hostile} && dem=${chain_scene}/dem.tif &&
     ${SWATH_GDAL_TRANSLATE} -q -a_srs EPSG:4326 -a_ullr 137 -4 138 -5 $dem earth_dem.tif &&
     ${SWATH_GDAL_TRANSLATE} -q -a_srs '+proj=geocent +a=3396190 +b=3376200 +units=m' $dem geocentric_dem.tif &&
     ${SWATH_GDAL_TRANSLATE} -q -a_ullr 0 10 1 9 $dem far_dem.tif &&
     head -c $(( $(wc -c < $dem) / 2 )) $dem > truncated_dem.tif")
  set_tests_properties(cli.hostile_dems_setup PROPERTIES LABELS cli FIXTURES_REQUIRED chain_scene
                       FIXTURES_SETUP hostile_dems)
  set(linescan ${chain_scene}/linescan.json)
  swath_cli_failure(dem2image_earth_dem
                    "earth_dem.tif is not of the ISD's body: its SRS 'WGS 84' has an equatorial radius of 6378137 m"
                    dem2image ${linescan} ${hostile}/earth_dem.tif ${chain_dir}/never.tif)
  swath_cli_failure(ortho_earth_dem "earth_dem.tif is not of the ISD's body" ortho ${linescan}
                    ${chain_scene}/linescan_image.tif ${hostile}/earth_dem.tif ${chain_dir}/never.tif)
  swath_cli_failure(dem2image_geocentric_dem "geocentric_dem.tif as a DEM: .*neither geographic nor projected"
                    dem2image ${linescan} ${hostile}/geocentric_dem.tif ${chain_dir}/never.tif)
  swath_cli_failure(dem2image_truncated_dem "cannot read .*truncated_dem.tif|truncated_dem.tif is not a raster"
                    dem2image ${linescan} ${hostile}/truncated_dem.tif ${chain_dir}/never.tif)
  swath_cli_test(ortho_far_dem "swath: warning: no pixel of .*far_ortho.tif sees the image: does .*far_dem.tif cover"
                 ortho ${linescan} ${chain_scene}/linescan_image.tif ${hostile}/far_dem.tif
                 ${hostile}/far_ortho.tif --quiet)
  swath_cli_test(dem2image_far_dem "the image sees none of .*far_dem.tif's pixels"
                 dem2image ${linescan} ${hostile}/far_dem.tif ${hostile}/far_lut.tif --quiet)
  set(hostile_failures dem2image_earth_dem ortho_earth_dem dem2image_geocentric_dem
      dem2image_truncated_dem)
  foreach(t IN LISTS hostile_failures ITEMS ortho_far_dem dem2image_far_dem)
    set_tests_properties(cli.${t} PROPERTIES FIXTURES_REQUIRED "chain_scene;hostile_dems")
  endforeach()
  list(APPEND chain_failures ${hostile_failures})
endif()
file(WRITE ${chain_dir}/nothing_left.cmake
     "file(GLOB left \"${chain_dir}/*never*\" \"${chain_dir}/.*never*\")\n"
     "if(left)\n  message(FATAL_ERROR \"left behind: \${left}\")\nendif()\n")
add_test(NAME cli.ortho_grid_failures_leave_nothing COMMAND ${CMAKE_COMMAND} -P ${chain_dir}/nothing_left.cmake)
list(TRANSFORM chain_failures PREPEND cli.)
set_tests_properties(cli.ortho_grid_failures_leave_nothing PROPERTIES LABELS cli DEPENDS "${chain_failures}")

# The Python module (engine/python): pytest suites and the stubs' mypy check.
if(SWATH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Scale-out on the real engines (tests/engine/cli/cluster_*.sh): GNU parallel runs the parts of
# swath plan's jobs and the mosaics must equal the single runs; parts stopped by SIGTERM and a
# resubmission with --skip-existing; a one-node Slurm cluster started in the test's folder runs
# the job array of scripts/cluster/ (skipped, with the reason, where Slurm cannot start).
add_test(NAME cluster.parallel_parts_mosaic_as_single_run
         COMMAND bash ${cli_scripts}/cluster_parallel.sh $<TARGET_FILE:swath>
                 ${CMAKE_CURRENT_BINARY_DIR}/cluster_parallel ${CMAKE_SOURCE_DIR})
add_test(NAME cluster.sigterm_then_skip_existing
         COMMAND bash ${cli_scripts}/cluster_resubmit.sh $<TARGET_FILE:swath>
                 ${CMAKE_CURRENT_BINARY_DIR}/cluster_resubmit ${CMAKE_SOURCE_DIR})
set_tests_properties(cluster.parallel_parts_mosaic_as_single_run cluster.sigterm_then_skip_existing
                     PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME slurm.one_node_job_array
         COMMAND bash ${cli_scripts}/cluster_slurm.sh $<TARGET_FILE:swath>
                 ${CMAKE_CURRENT_BINARY_DIR}/cluster_slurm ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm.one_node_job_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77
                     TIMEOUT 300 RUN_SERIAL TRUE)
# Bad values for the scale-out options and commands: one line naming what is wrong.
swath_cli_failure(tile_index_too_large "--tile 8/8: I must be from 0 to N - 1" dem2image
                  /no/isd.json /no/dem.tif ${CMAKE_CURRENT_BINARY_DIR}/never.tif --tile 8/8)
swath_cli_failure(tile_not_numbers "--tile one/8: I and N must be whole numbers" ortho
                  /no/isd.json /no/image.tif /no/dem.tif ${CMAKE_CURRENT_BINARY_DIR}/never.tif
                  --tile one/8)
swath_cli_failure(tile_zero_parts "--tile 0/0: N, the number of parts, must be at least 1"
                  ortho-grid /no/isd.json ${CMAKE_CURRENT_BINARY_DIR}/never.tif --tile 0/0)
swath_cli_failure(plan_missing_table "/no/such/jobs.csv: cannot open the file" plan
                  /no/such/jobs.csv)
swath_cli_failure(mosaic_missing_part "cannot mosaic /no/such/part.tif: no such file" mosaic
                  ${CMAKE_CURRENT_BINARY_DIR}/never.vrt /no/such/part.tif)
