def k_surprised_head_up_then_calm():
    """A startled rise nose up with the alert sound, a small hop back, then a slow stand."""
    play_sound(sound="alert")
    set_body_pose(height=0.08, pitch=-0.35, speed_scale=1.0)
    walk(distance=-0.15, speed=0.5)
    wait(seconds=0.5)
    stand(speed_scale=0.3)
