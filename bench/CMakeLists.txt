add_executable(skillseq
  main.cpp
  json_writer.cpp
  cmd_world.cpp
  sweep_script.cpp
)
target_link_libraries(skillseq PRIVATE skillseq::world CLI11::CLI11)
