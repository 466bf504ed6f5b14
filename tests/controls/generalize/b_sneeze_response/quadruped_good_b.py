def b_sneeze_response(color: str = "cyan"):
    """When the person stands still in front, glow gently and tilt the body towards them, then stand."""
    p = wait_for_person(max_distance=2.5, timeout=15.0)
    if p is None:
        return
    for i in range(40):
        p = nearest_person()
        if not p.walking:
            break
        wait(seconds=0.1)
    set_leds(color=color, pattern="pulse", brightness=0.6, duration=2.0)
    set_body_pose(roll=0.15, yaw=0.1, speed_scale=0.4)
    wait(seconds=1.0)
    stand(speed_scale=0.4)
