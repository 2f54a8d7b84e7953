<launch>
  <!-- The wheel-reconfig node alone, with a parameter file (default: the shipped one). -->
  <arg name="params_file" default="$(find-pkg-share wheel_reconfig)/config/node.yaml"/>
  <arg name="namespace" default=""/>
  <node pkg="wheel_reconfig" exec="wheel-reconfig" name="wheel_reconfig"
        namespace="$(var namespace)" args="node" output="screen">
    <param from="$(var params_file)"/>
  </node>
</launch>
