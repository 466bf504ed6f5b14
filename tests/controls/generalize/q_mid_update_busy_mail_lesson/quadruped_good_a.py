def q_mid_update_busy_mail_lesson():
    """Blinks yellow as they come, and turns its body towards them to show it has seen them."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    set_leds(color="yellow", pattern="blink", duration=6.0)
    yaw = max(-0.5, min(0.5, p.bearing))
    set_body_pose(yaw=yaw)
    wait(seconds=6.0)
