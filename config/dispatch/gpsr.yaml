# How gpsr_executive's Dispatch hands each GPSR command to the robot's skills (the default for
# ~domain gpsr; fbm3.yaml beside it for FBM3, or a team's own file with ~dispatch).
#   type: service  -> calls NAME (robot_nlu/Execute: Command in, success + message out)
#   type: action   -> sends a robot_nlu/ExecuteAction goal to NAME and waits for the result
#   type: topic    -> publishes the robot_nlu/Command on NAME (fire and forget)
# requires: slots the skill cannot do without; a command missing one goes to clarification.
# timeout: seconds a skill has to answer (waiting for its server included), for every skill below
#   and for one skill with its own `timeout:`; a skill that does not answer in time is a failed
#   command, and the executive goes on with the next instruction.
timeout: 60.0
actions:
  motion: {type: action, name: /skills/motion, requires: [destination]}
  meet:   {type: service, name: /skills/meet, requires: [person]}
  grasp:  {type: action, name: /skills/grasp, requires: [object]}
  place:  {type: action, name: /skills/place, requires: []}
  take:   {type: action, name: /skills/take, requires: [object]}
  tell:   {type: service, name: /skills/tell, requires: []}
  answer: {type: service, name: /skills/answer, requires: []}
  find:   {type: service, name: /skills/find, requires: []}
  guide:  {type: service, name: /skills/guide, requires: [person]}
  follow: {type: service, name: /skills/follow, requires: [person]}
# Every command is also published here, for loggers and teams that listen rather than serve.
announce: /skills/commands
