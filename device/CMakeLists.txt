# device: one library per folder, each linking only the layers its code may include
# (docs/architecture.md sections 1 and 2), from the bottom up:
#  - device_common (common/): the clock, the atomic file writer and real-time thread priority,
#    below every driver; plain C++ and the threads library.
#  - transport (transport/): byte transports (libserialport, pseudo-terminals) and the port list.
#  - dynamixel (dynamixel/), witmotion (witmotion/): the protocols and the bench bring-up of the
#    servos and the IMU, on the transport.
#  - simulation (simulation/): the in-process plants (the quasi-static ball on the model, the
#    physics bench on MuJoCo), the simulated IMU's imperfections and servo motion, and the plant's
#    truth they report.
#  - recording (recording/): what a hand measures and a session keeps (samples, the kind of hand,
#    the IMU correction), session.json and samples.csv, and their writer, reader and recorder.
#  - hand (hand/): the Hand seam and the serial, simulated and replay hands, their factory, the
#    safety limits and the bench profile.
#  - run (run/): run control (plan + hand + recorder + evaluator), the sweep and the feedback loops.
#  - emulators (emulators/): the Dynamixel and WitMotion devices on pseudo-terminals that
#    ballcloth-sim and the tests use; nothing that ships as a hand needs them.
ballcloth_add_layer(device_common FOLDERS device/common
  PUBLIC_DEPS Threads::Threads)

ballcloth_add_layer(transport FOLDERS device/transport
  PRIVATE_DEPS PkgConfig::LIBSERIALPORT)

ballcloth_add_layer(dynamixel FOLDERS device/dynamixel
  PUBLIC_DEPS ballcloth::transport ballcloth::device_common Eigen3::Eigen
              nlohmann_json::nlohmann_json)

ballcloth_add_layer(witmotion FOLDERS device/witmotion
  PUBLIC_DEPS ballcloth::transport ballcloth::device_common Eigen3::Eigen)

ballcloth_add_layer(simulation FOLDERS device/simulation
  PUBLIC_DEPS ballcloth::model nlohmann_json::nlohmann_json
  PRIVATE_DEPS mujoco::mujoco)

ballcloth_add_layer(recording FOLDERS device/recording
  PUBLIC_DEPS ballcloth::dynamixel ballcloth::simulation ballcloth::device_common ballcloth::model
              nlohmann_json::nlohmann_json
  PRECOMPILE <Eigen/Dense> <nlohmann/json.hpp>)

ballcloth_add_layer(hand FOLDERS device/hand
  PUBLIC_DEPS ballcloth::recording ballcloth::dynamixel ballcloth::witmotion ballcloth::transport
              ballcloth::simulation ballcloth::device_common ballcloth::model Threads::Threads
  PRECOMPILE <Eigen/Dense> <nlohmann/json.hpp>)

ballcloth_add_layer(run FOLDERS device/run
  PUBLIC_DEPS ballcloth::hand ballcloth::recording ballcloth::model
  PRIVATE_DEPS PkgConfig::PLPLOT
  PRECOMPILE <Eigen/Dense> <nlohmann/json.hpp>)

ballcloth_add_layer(emulators FOLDERS device/emulators
  PUBLIC_DEPS ballcloth::dynamixel ballcloth::witmotion ballcloth::transport ballcloth::simulation
              ballcloth::model
  PRECOMPILE <Eigen/Dense>)
