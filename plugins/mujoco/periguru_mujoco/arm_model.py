"""The arm in MJCF: five position-controlled hinge joints with the limits of `kinematics.ArmGeometry`,
standing at its *true* base pose (nominal pose + offset, unknown to the actuator), and a capacitive
stylus whose rubber tip rides on a sprung slide joint, so that pressing deeper presses harder."""

from __future__ import annotations

import math

from periguru.rig.kinematics import JOINTS

from .settings import ArmSettings

ARM_GROUP = 2  # geom group of every arm part (hidden to prove the camera's view is clear)
TIP_GEOM, TIP_JOINT = "stylus_tip", "stylus_spring"
JOINT_NAMES = tuple(f"arm_{name}" for name in JOINTS)
SERVO_KP, SERVO_KV = 200.0, 2.5


def _range(lo: float, hi: float) -> str:
    return f'range="{lo:.6f} {hi:.6f}"'


def arm_bodies_xml(arm: ArmSettings) -> str:
    g = arm.geometry()
    base = arm.true_base()
    lim = list(zip(g.lower, g.upper))
    tip = arm.tip_radius
    common = f'group="{ARM_GROUP}"'
    return f"""
    <body name="arm_base" pos="{base.x:.6f} {base.y:.6f} 0" euler="0 0 {base.yaw:.6f}" gravcomp="1">
      <geom type="cylinder" size="0.045 0.015" pos="0 0 0.015" material="servo" {common} mass="0.5"/>
      <body name="arm_turntable" pos="0 0 0.03" gravcomp="1">
        <joint name="{JOINT_NAMES[0]}" type="hinge" axis="0 0 1" {_range(*lim[0])} damping="0.05" armature="0.01"/>
        <geom type="box" size="0.025 0.03 0.02" pos="0 0 0.02" material="arm" {common} mass="0.08"/>
        <geom type="cylinder" size="0.012 0.034" pos="0 0 {g.shoulder_height - 0.03:.6f}" euler="1.5708 0 0"
              material="servo" {common} mass="0.05"/>
        <body name="arm_upper" pos="0 0 {g.shoulder_height - 0.03:.6f}" gravcomp="1">
          <joint name="{JOINT_NAMES[1]}" type="hinge" axis="0 1 0" {_range(*lim[1])} damping="0.05" armature="0.01"/>
          <geom type="capsule" fromto="0 0 0 0 0 {g.upper_arm:.6f}" size="0.011" material="arm" {common} mass="0.06"/>
          <body name="arm_forearm" pos="0 0 {g.upper_arm:.6f}" gravcomp="1">
            <joint name="{JOINT_NAMES[2]}" type="hinge" axis="0 1 0" {_range(*lim[2])} damping="0.05" armature="0.01"/>
            <geom type="cylinder" size="0.011 0.024" euler="1.5708 0 0" material="servo" {common} mass="0.05"/>
            <geom type="capsule" fromto="0 0 0 0 0 {g.forearm:.6f}" size="0.01" material="arm" {common} mass="0.05"/>
            <body name="arm_wrist" pos="0 0 {g.forearm:.6f}" gravcomp="1">
              <joint name="{JOINT_NAMES[3]}" type="hinge" axis="0 1 0" {_range(*lim[3])} damping="0.05" armature="0.01"/>
              <geom type="cylinder" size="0.01 0.022" euler="1.5708 0 0" material="servo" {common} mass="0.04"/>
              <body name="arm_hand" gravcomp="1">
                <joint name="{JOINT_NAMES[4]}" type="hinge" axis="0 0 1" {_range(*lim[4])} damping="0.05" armature="0.005"/>
                <geom type="box" size="0.014 0.018 0.025" pos="0 0 0.03" material="arm" {common} mass="0.05"/>
                <geom type="cylinder" fromto="0 0 0.05 0 0 {g.hand - 0.012:.6f}" size="0.004" material="stylus"
                      {common} mass="0.01"/>
                <body name="stylus_tip_body" pos="0 0 {g.hand:.6f}" gravcomp="1">
                  <joint name="{TIP_JOINT}" type="slide" axis="0 0 1" range="-0.012 0.0005"
                         stiffness="{arm.tip_stiffness}" springref="0" damping="3"/>
                  <geom name="{TIP_GEOM}" class="solid" type="sphere" size="{tip:.6f}" material="stylus"
                        {common} mass="0.002" condim="3"/>
                  <geom type="cylinder" fromto="0 0 -0.012 0 0 -{tip:.6f}" size="{tip * 0.8:.6f}" material="stylus"
                        {common} mass="0.001"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>"""


def arm_actuators_xml(arm: ArmSettings) -> str:
    g = arm.geometry()
    lines = [
        f'    <position name="servo_{name}" joint="{joint}" kp="{SERVO_KP}" kv="{SERVO_KV}" '
        f'ctrlrange="{lo:.6f} {hi:.6f}" forcerange="-{2.0 * math.pi:.3f} {2.0 * math.pi:.3f}"/>'
        for name, joint, lo, hi in zip(JOINTS, JOINT_NAMES, g.lower, g.upper)
    ]
    return "  <actuator>\n" + "\n".join(lines) + "\n  </actuator>"
