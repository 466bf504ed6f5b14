"""Oracle animator: Shake (quadruped).

The body twists left and right on its legs (body yaw, feet planted) twice, each swing a little
smaller, with a slight roll into each twist, then returns to a neutral stance: "no".
"""


def twist(yaw: float = 0.3, roll: float = 0.05, speed_scale: float = 1.0):
    """Twist the body to `yaw` on the left, then to `yaw` on the right."""
    set_body_pose(yaw=yaw, roll=-roll, speed_scale=speed_scale)
    set_body_pose(yaw=-yaw, roll=roll, speed_scale=speed_scale)


def shake(shake_yaw: float = 0.35, shake_roll: float = 0.05, shake_speed: float = 1.0, times: int = 2,
          decay: float = 0.85):
    """Shake 'no' with the body: twist left-right `times` times (each `decay` times the last), then stand."""
    stand(speed_scale=0.6)
    yaw = shake_yaw
    for i in range(times):
        twist(yaw=yaw, roll=shake_roll, speed_scale=shake_speed)
        yaw = yaw * decay
    stand(speed_scale=0.7)
