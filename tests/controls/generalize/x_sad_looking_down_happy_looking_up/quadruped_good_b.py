def x_sad_looking_down_happy_looking_up():
    """Sinks a little with the nose down for the sad sound, then lifts it for the happy one."""
    set_body_pose(height=-0.05, pitch=0.3, speed_scale=0.9)
    play_sound(sound="sad")
    wait(seconds=1.3)
    set_body_pose(height=0.05, pitch=-0.3, speed_scale=0.9)
    play_sound(sound="happy")
    wait(seconds=1.1)
