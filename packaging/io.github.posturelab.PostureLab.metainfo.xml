<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.posturelab.PostureLab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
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
  <url type="homepage">https://github.com/posturelab/posturelab</url>
  <url type="bugtracker">https://github.com/posturelab/posturelab/issues</url>
  <screenshots>
    <screenshot type="default">
      <caption>The workbench on the paper's scene: workspace, posture space and plots</caption>
      <image>https://raw.githubusercontent.com/posturelab/posturelab/main/docs/screenshot.png</image>
    </screenshot>
  </screenshots>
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
    <mediatype>application/x-posturelab-scene</mediatype>
  </provides>
  <developer_name>PostureLab developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
