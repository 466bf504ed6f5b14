def x_sad_looking_down_happy_looking_up():
    """Nose down, sad sound; nose up, happy sound; level again."""
    set_body_pose(pitch=0.35)
    play_sound(sound="sad")
    wait(seconds=1.3)
    set_body_pose(pitch=-0.35)
    play_sound(sound="happy")
    wait(seconds=1.1)
    stand()
