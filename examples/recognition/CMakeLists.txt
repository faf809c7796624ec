find_package(CLI11 CONFIG REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

# The landmark posters' textures of a sim scene file as images (the source
# of the poster cascade's positives, scripts/train-poster-cascade.sh).
# The cascade trainer, the landmark locator and the object recognizer are
# subcommands of the horopter program (apps/horopter).
if(TARGET horopter::sim)
  add_executable(poster_textures poster_textures.cpp)
  target_link_libraries(poster_textures PRIVATE horopter::sim CLI11::CLI11 opencv_imgcodecs opencv_imgproc)
  horopter_target_warnings(poster_textures)
endif()
