"""The wheel-reconfig node alone, with a parameter file (default: the shipped one)."""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def generate_launch_description():
    share = get_package_share_directory("wheel_reconfig")
    return LaunchDescription([
        DeclareLaunchArgument(
            "params_file", default_value=os.path.join(share, "config", "node.yaml"),
            description="ROS 2 parameter file of the node"),
        DeclareLaunchArgument("namespace", default_value="", description="node namespace"),
        Node(
            package="wheel_reconfig",
            executable="wheel-reconfig",
            name="wheel_reconfig",
            namespace=LaunchConfiguration("namespace"),
            arguments=["node"],
            parameters=[LaunchConfiguration("params_file")],
            output="screen",
        ),
    ])
