<launch>
  <!-- The wheel-reconfig node and the HIL plant node on a course, both in one namespace. -->
  <arg name="params_file" default="$(find-pkg-share wheel_reconfig)/config/node.yaml"/>
  <arg name="course" default="$(find-pkg-share wheel_reconfig)/config/courses/sand_to_loam_hill.yaml"/>
  <arg name="namespace" default="rover"/>
  <node pkg="wheel_reconfig" exec="wheel-reconfig" name="wheel_reconfig"
        namespace="$(var namespace)" args="node" output="screen">
    <param from="$(var params_file)"/>
  </node>
  <node pkg="wheel_reconfig" exec="wheel-reconfig" name="wheel_plant"
        namespace="$(var namespace)" args="plant --course $(var course)" output="screen"/>
</launch>
