def d_lifts_out_of_order():
    """Two beeps to stop them, and a shake of the body towards the lifts ('no')."""
    p = wait_for_person(max_distance=3.6, timeout=10.0)
    if p is None:
        return
    play_sound(sound="beep")
    wait(seconds=0.4)
    play_sound(sound="beep")
    set_body_pose(yaw=0.3, speed_scale=1.0)
    set_body_pose(yaw=-0.3, speed_scale=1.0)
    stand(speed_scale=1.0)
