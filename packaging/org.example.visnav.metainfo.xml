<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo (docs/packaging.md); validated by packaging/check-package.sh. -->
<component type="desktop-application">
  <id>org.example.visnav</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>VisNav</name>
  <summary>Teach a mobile robot by demonstration and run missions on vision alone</summary>
  <description>
    <p>
      VisNav is an operator application with which a mobile robot is taught by demonstration:
      the operator drives it and captures waypoints with omnidirectional and pan-tilt reference
      views into a topological map. The robot then runs missions on vision alone: topological
      localization, reactive visual behaviours, visual homing between waypoints and
      image-moment visual servoing of its gripper.
    </p>
    <p>
      It runs against a rendered simulated office or against real hardware through plugins
      (USB cameras, ROS robots via rosbridge, a gamepad for teleoperation), with the same
      controllers.
    </p>
  </description>
  <launchable type="desktop-id">org.example.visnav.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>robot</keyword>
    <keyword>navigation</keyword>
    <keyword>visual servoing</keyword>
  </keywords>
  <provides>
    <binary>visnav</binary>
    <binary>visnav-cli</binary>
  </provides>
  <developer_name>VisNav developers</developer_name>
  <update_contact>visnav@example.org</update_contact>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14"/>
  </releases>
</component>
