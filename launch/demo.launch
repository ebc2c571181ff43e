<launch>
  <!-- The whole loop without a robot: NLU, SMACH executive (with introspection) and simulated skills.
       On a robot, leave out sim_skills (sim:=false) and point dispatch at your own skills. -->
  <arg name="domain" default="gpsr" doc="gpsr or fbm3"/>
  <arg name="model" default="$(find robot_nlu)/models/$(arg domain)" doc="model bundle folder"/>
  <arg name="mode" default="remote" doc="remote: the executive calls nlu_server; in_process: it loads the model itself"/>
  <arg name="nlu" default="robot_nlu" doc="nlu_server's node name (the stage services' namespace)"/>
  <arg name="dispatch" default="$(find robot_nlu)/config/dispatch/$(arg domain).yaml" doc="action -> skill rules"/>
  <arg name="asr" default="false" doc="also listen to speech on ~audio_file / ~audio"/>
  <arg name="asr_engine" default="whisper" doc="whisper or pocketsphinx"/>
  <arg name="arena" default="" doc="the semantic map: slot values are grounded in it, places not in it asked about, and its words bias speech recognition (empty: the model's arena; none: no grounding)"/>
  <arg name="dialogue" default="true" doc="ask the person what a command lacks (the Clarify state) instead of stopping"/>
  <arg name="answer_timeout" default="10.0" doc="seconds to wait for an answer to a question"/>
  <arg name="confirm" default="false" doc="say the whole instruction back and wait for a yes before doing it"/>
  <arg name="queue_size" default="3" doc="instructions waiting while one runs; more are dropped, and said so"/>
  <arg name="respawn" default="true" doc="restart nodes that die"/>
  <arg name="sim" default="true" doc="start sim_skills in place of a robot's skills"/>
  <arg name="view" default="false" doc="serve a live view of the state machine on http://localhost:VIEW_PORT/"/>
  <arg name="view_port" default="8765" doc="port of the live view"/>
  <arg name="listen" default="false" doc="listen to a microphone stream and hand what is heard to the executive"/>
  <arg name="audio_topic" default="/audio/audio" doc="where audio_capture publishes (audio_common_msgs/AudioData)"/>
  <include file="$(find robot_nlu)/launch/nlu.launch">
    <arg name="domain" value="$(arg domain)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="name" value="$(arg nlu)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="arena" value="$(arg arena)"/>
  </include>
  <node if="$(arg sim)" pkg="robot_nlu" type="sim_skills" name="sim_skills" output="screen" respawn="$(arg respawn)">
    <param name="domain" value="$(arg domain)"/>
    <param name="dispatch" value="$(arg dispatch)"/>
  </node>
  <node pkg="robot_nlu" type="gpsr_executive" name="gpsr_executive" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <param name="domain" value="$(arg domain)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="model" value="$(arg model)"/>
    <param name="nlu" value="$(arg nlu)"/>
    <param name="dispatch" value="$(arg dispatch)"/>
    <param name="asr" value="$(arg asr)"/>
    <param name="asr_engine" value="$(arg asr_engine)"/>
    <param name="arena" value="$(arg arena)"/>
    <param name="dialogue" value="$(arg dialogue)"/>
    <param name="answer_timeout" value="$(arg answer_timeout)"/>
    <param name="confirm" value="$(arg confirm)"/>
    <param name="queue_size" value="$(arg queue_size)"/>
  </node>
  <node if="$(arg listen)" pkg="robot_nlu" type="listener" name="listener" output="screen" respawn="$(arg respawn)">
    <remap from="audio" to="$(arg audio_topic)"/>
    <!-- deaf while the executive's voice speaks -->
    <remap from="speaking" to="gpsr_executive/speaking"/>
    <param name="nlu" value="$(arg nlu)"/>
    <param name="arena" value="$(arg arena)"/>
    <param name="forward" value="gpsr_executive/instruction"/>
  </node>
  <node if="$(arg view)" pkg="robot_nlu" type="smach_view" name="smach_view" output="screen" respawn="$(arg respawn)">
    <param name="port" value="$(arg view_port)"/>
    <param name="server" value="gpsr_executive"/>
  </node>
</launch>
