def d_nod_twice_happy_same_time():
    """Two body nods with the happy sound and a yellow glow starting together."""
    set_leds(color="yellow", pattern="solid", duration=1.5)
    play_sound(sound="happy")
    set_body_pose(pitch=0.25, speed_scale=0.9)
    stand(speed_scale=0.9)
    set_body_pose(pitch=0.25, speed_scale=0.9)
    stand(speed_scale=0.9)
