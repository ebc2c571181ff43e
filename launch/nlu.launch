<launch>
  <!-- Only the NLU: NAME/parse and the stage services (NAME/split, classify, check_other, fill_slots). -->
  <arg name="domain" default="gpsr" doc="default domain of the parse service: gpsr or fbm3"/>
  <arg name="model" default="$(find robot_nlu)/models/$(arg domain)" doc="model bundle folder"/>
  <arg name="name" default="robot_nlu" doc="node name, and so the services' namespace (/NAME/parse)"/>
  <arg name="threads" default="1" doc="torch threads for parsing"/>
  <arg name="arena" default="" doc="semantic map the slot values are grounded in: an arena name, YAML or CompetitionTemplate folder (empty: the model's; none: no grounding)"/>
  <arg name="respawn" default="true" doc="restart nlu_server if it dies"/>
  <arg name="listen" default="false" doc="also listen to a microphone stream (audio_common_msgs/AudioData on audio_topic)"/>
  <arg name="audio_topic" default="/audio/audio" doc="where audio_capture publishes"/>
  <node pkg="robot_nlu" type="nlu_server" name="$(arg name)" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <param name="domain" value="$(arg domain)"/>
    <param name="model" value="$(arg model)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="arena" value="$(arg arena)"/>
  </node>
  <node if="$(arg listen)" pkg="robot_nlu" type="listener" name="listener" output="screen" respawn="$(arg respawn)">
    <remap from="audio" to="$(arg audio_topic)"/>
    <param name="nlu" value="$(arg name)"/>
    <param name="arena" value="$(arg arena)"/>
  </node>
</launch>
