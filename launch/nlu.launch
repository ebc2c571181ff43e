<launch>
  <!-- Only the NLU: /robot_nlu/parse and the stage services. -->
  <arg name="domain" default="gpsr"/>
  <arg name="model" default="$(find robot_nlu)/models/$(arg domain)"/>
  <node pkg="robot_nlu" type="nlu_server" name="robot_nlu" output="screen" respawn="true" respawn_delay="1">
    <param name="domain" value="$(arg domain)"/>
    <param name="model" value="$(arg model)"/>
  </node>
</launch>
