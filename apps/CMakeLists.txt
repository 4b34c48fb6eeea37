# Thin command-line tools: flags -> settings struct -> one library call -> output.
function(stormer_app name src)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} CLI11::CLI11)
  endif()
endfunction()

stormer_app(trace-check trace_check.cc stormer_trace)
stormer_app(benchmark benchmark.cc stormer_sim_bench stormer_skills stormer_tactics
            stormer_transfer nlohmann_json::nlohmann_json)
stormer_app(demo demo.cc stormer_sim stormer_rl)
stormer_app(replay replay.cc stormer_view stormer_rl)
stormer_app(train-kick train_kick.cc stormer_skills)
stormer_app(train-skill train_skill.cc stormer_skills)
stormer_app(train-attack train_attack.cc stormer_tactics)
stormer_app(train-2v1 train_2v1.cc stormer_tactics)
stormer_app(train-2v2 train_2v2.cc stormer_tactics)
stormer_app(train-ppq train_ppq.cc stormer_tactics)
