def b_happy_then_sad_dark(bounce: float = 0.05, slump: float = -0.15):
    """Bounce up with the happy sound, then slump down with the sad one; no LEDs."""
    play_sound(sound="happy")
    set_body_pose(height=bounce, pitch=-0.1, speed_scale=0.8)
    stand(speed_scale=0.8)
    wait(seconds=0.5)
    play_sound(sound="sad")
    set_body_pose(height=slump, pitch=0.2, speed_scale=0.3)
    wait(seconds=0.5)
    stand(speed_scale=0.5)
