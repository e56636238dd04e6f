add_library(feint_motion STATIC
  BodyPart.cpp
  Clip.cpp
  ForwardKinematics.cpp
  MotionLibrary.cpp
  MotionLibraryFile.cpp
  PlacedPose.cpp
  Placement.cpp
  Skeleton.cpp
)
add_library(feint::motion ALIAS feint_motion)
target_include_directories(feint_motion PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_motion PUBLIC feint::core glm::glm nlohmann_json::nlohmann_json
                                   PRIVATE feint::warnings)
feint_embed_text(feint_motion kMotionLibrarySchema
                 ${PROJECT_SOURCE_DIR}/scenarios/motions/motion-library.schema.json)
