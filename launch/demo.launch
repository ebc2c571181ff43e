<launch>
  <!-- The whole loop without a robot: NLU, SMACH executive (with introspection) and simulated skills. -->
  <arg name="domain" default="gpsr"/>
  <arg name="model" default="$(find robot_nlu)/models/$(arg domain)"/>
  <arg name="mode" default="remote"/>
  <include file="$(find robot_nlu)/launch/nlu.launch">
    <arg name="domain" value="$(arg domain)"/>
    <arg name="model" value="$(arg model)"/>
  </include>
  <node pkg="robot_nlu" type="sim_skills" name="sim_skills" output="screen"/>
  <node pkg="robot_nlu" type="gpsr_executive" name="gpsr_executive" output="screen">
    <param name="domain" value="$(arg domain)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="model" value="$(arg model)"/>
  </node>
</launch>
