<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.posturelab.PostureLab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>PostureLab</name>
  <summary>Workbench for curve-constrained hyper-redundant manipulators</summary>
  <description>
    <p>
      PostureLab simulates planar arms of many links whose posture lies on a serpenoid
      curve, so that three numbers fix every joint angle. Drag obstacles and posture-space
      waypoints, watch the arm follow the path under a feedforward, PD, open-loop or
      computed-torque controller, and see torques and tracking errors plotted as it moves.
    </p>
    <p>Features:</p>
    <ul>
      <li>Serpenoid kinematics with closed-form and tip-exact inverse kinematics</li>
      <li>Exact rigid-body dynamics of the arm, or a Box2D plant with obstacles</li>
      <li>Scenes saved as JSON, with example scenes included</li>
      <li>posturelab-cli for headless runs, kinematics and scene validation</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.posturelab.PostureLab.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>robot</keyword>
    <keyword>manipulator</keyword>
    <keyword>serpenoid</keyword>
    <keyword>kinematics</keyword>
    <keyword>dynamics</keyword>
  </keywords>
  <provides>
    <binary>posturelab</binary>
    <binary>posturelab-cli</binary>
  </provides>
  <developer_name>PostureLab developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
