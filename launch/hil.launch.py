"""The wheel-reconfig node and the HIL plant node on a course, both in one namespace."""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def generate_launch_description():
    share = get_package_share_directory("wheel_reconfig")
    ns = LaunchConfiguration("namespace")
    return LaunchDescription([
        DeclareLaunchArgument(
            "params_file", default_value=os.path.join(share, "config", "node.yaml"),
            description="ROS 2 parameter file of the node"),
        DeclareLaunchArgument(
            "course", default_value=os.path.join(share, "config", "courses",
                                                 "sand_to_loam_hill.yaml"),
            description="course the plant drives"),
        DeclareLaunchArgument("namespace", default_value="rover", description="namespace"),
        Node(
            package="wheel_reconfig",
            executable="wheel-reconfig",
            name="wheel_reconfig",
            namespace=ns,
            arguments=["node"],
            parameters=[LaunchConfiguration("params_file")],
            output="screen",
        ),
        Node(
            package="wheel_reconfig",
            executable="wheel-reconfig",
            name="wheel_plant",
            namespace=ns,
            arguments=["plant", "--course", LaunchConfiguration("course")],
            output="screen",
        ),
    ])
