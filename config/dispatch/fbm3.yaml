# How gpsr_executive's Dispatch hands FBM3 (RoCKIn/ERL frame) commands to the robot's skills;
# see gpsr.yaml beside this file for the three target types. FBM3 arguments are whole spans
# ("to the kitchen", "the red mug"), sent to the skills as said. timeout: seconds a skill has to
# answer, for all (here) or for one skill (its own `timeout:`); then the command has failed.
timeout: 60.0
actions:
  MOTION:    {type: action, name: /skills/motion, requires: [goal]}
  SEARCHING: {type: service, name: /skills/find, requires: [theme]}
  TAKING:    {type: action, name: /skills/take, requires: [theme]}
  PLACING:   {type: action, name: /skills/place, requires: [theme]}
  BRINGING:  {type: action, name: /skills/bring, requires: [theme]}
announce: /skills/commands
