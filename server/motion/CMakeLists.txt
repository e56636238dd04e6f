add_library(feint_motion STATIC
  BodyPart.cpp
  BvhFile.cpp
  BvhForwardKinematics.cpp
  BvhImporter.cpp
  BvhParser.cpp
  BvhRetargeter.cpp
  BvhSkeletonMap.cpp
  Clip.cpp
  ClipAnalysis.cpp
  ClipWarp.cpp
  ForwardKinematics.cpp
  MocapWalk.cpp
  MotionLibrary.cpp
  MotionGraph.cpp
  MotionLog.cpp
  MotionQuality.cpp
  MotionLibraryFile.cpp
  PlacedPose.cpp
  PoseDistance.cpp
  PoseVectors.cpp
  Placement.cpp
  SegmentPlayback.cpp
  StopPaths.cpp
  Skeleton.cpp
  synth/ClipRecipes.cpp
  synth/ContactAnchor.cpp
  synth/CollapseBuilder.cpp
  synth/CrawlBuilder.cpp
  synth/GaitBuilder.cpp
  synth/MotionSynthesizer.cpp
  synth/PoseRig.cpp
  synth/RootPath.cpp
  synth/StepPlan.cpp
)
add_library(feint::motion ALIAS feint_motion)
target_include_directories(feint_motion PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(feint_motion PUBLIC feint::core glm::glm nlohmann_json::nlohmann_json
                                   PRIVATE feint::warnings)
feint_embed_text(feint_motion kMotionLibrarySchema
                 ${PROJECT_SOURCE_DIR}/scenarios/motions/motion-library.schema.json)
feint_embed_text(feint_motion kBvhSkeletonMapSchema
                 ${PROJECT_SOURCE_DIR}/scenarios/motions/bvh-maps/bvh-map.schema.json)
