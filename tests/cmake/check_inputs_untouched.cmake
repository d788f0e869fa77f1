# Every command refuses an output that is one of its inputs, before it writes anything: the same
# path, another spelling of it, a symbolic link, a hard link, a file a VRT input reads. Each
# refusal is one line naming both files, a non-zero exit, and the input is unchanged (its
# SHA-256 compared). PROGRAM is swath, SCENE a folder of `swath synth`, WORK a scratch folder.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/sub)
file(COPY ${SCENE}/dem.tif ${SCENE}/linescan.json ${SCENE}/linescan_image.tif DESTINATION ${WORK})
file(CREATE_LINK ${WORK}/dem.tif ${WORK}/sub/symlink.tif SYMBOLIC)
file(CREATE_LINK ${WORK}/dem.tif ${WORK}/sub/hardlink.tif)
file(WRITE ${WORK}/mosaic.vrt
  "<VRTDataset rasterXSize=\"1\" rasterYSize=\"1\">\n"
  "  <SRS>IAU_2015:49900</SRS>\n"
  "  <GeoTransform>0, 1, 0, 0, 0, -1</GeoTransform>\n"
  "  <VRTRasterBand dataType=\"Float32\" band=\"1\">\n"
  "    <SimpleSource>\n"
  "      <SourceFilename relativeToVRT=\"1\">dem.tif</SourceFilename><SourceBand>1</SourceBand>\n"
  "    </SimpleSource>\n"
  "  </VRTRasterBand>\n"
  "</VRTDataset>\n")

set(isd ${WORK}/linescan.json)
set(dem ${WORK}/dem.tif)
set(image ${WORK}/linescan_image.tif)
# name | expected words | arguments (separated by |)
set(cases
  "same_path@is the input DEM ${dem}@dem2image|${isd}|${dem}|${dem}"
  "other_spelling@is the input DEM ${dem}@dem2image|${isd}|${dem}|${WORK}/sub/../dem.tif"
  "symlink@sub/symlink.tif is the input DEM@dem2image|${isd}|${dem}|${WORK}/sub/symlink.tif"
  "hard_link@sub/hardlink.tif is the input DEM@dem2image|${isd}|${dem}|${WORK}/sub/hardlink.tif"
  "vrt_source@a file that the input DEM ${WORK}/mosaic.vrt reads@dem2image|${isd}|${WORK}/mosaic.vrt|${dem}"
  "isd@is the input ISD@dem2image|${isd}|${dem}|${isd}"
  "preview@--preview ${dem} is the input DEM@dem2image|${isd}|${dem}|${WORK}/lut.tif|--preview|${dem}"
  "ortho_image@is the input IMAGE@ortho|${isd}|${image}|${dem}|${WORK}/./linescan_image.tif"
  "ortho_grid_vrt@the output VRT ${image} is the input --image@ortho-grid|${isd}|${WORK}/geoloc.tif|--image|${image}|--vrt|${image}"
  "ortho_grid_dem@is the input --dem@ortho-grid|${isd}|${WORK}/sub/hardlink.tif|--dem|${dem}"
  "points@is the input ISD@image2ground|${isd}|--in|${isd}|--out|${WORK}/sub/../linescan.json"
  "two_outputs@are one file@dem2image|${isd}|${dem}|${WORK}/lut.tif|--preview|${WORK}/sub/../lut.tif")

file(SHA256 ${dem} dem_before)
file(SHA256 ${isd} isd_before)
file(SHA256 ${image} image_before)
set(failures 0)
foreach(case IN LISTS cases)
  string(REPLACE "@" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 expected)
  list(GET parts 2 args)
  string(REPLACE "|" ";" args "${args}")
  execute_process(COMMAND ${PROGRAM} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  message(STATUS "${name}: exit ${rc}: ${err}")
  if(rc EQUAL 0 OR NOT err MATCHES "^swath: error: the output" OR err MATCHES "\n")
    message(SEND_ERROR "${name}: expected one error line, got exit ${rc}: ${err}")
  endif()
  string(FIND "${err}" "${expected}" at)
  if(at EQUAL -1)
    message(SEND_ERROR "${name}: the line does not say '${expected}'")
  endif()
endforeach()
foreach(file dem isd image)
  file(SHA256 ${${file}} after)
  if(NOT after STREQUAL ${file}_before)
    message(SEND_ERROR "${${file}} changed")
  endif()
endforeach()
file(GLOB left ${WORK}/.* ${WORK}/sub/.* ${WORK}/lut.tif ${WORK}/geoloc.*)
if(left)
  message(SEND_ERROR "left behind: ${left}")
endif()
