def b_sad_then_hang_head(pitch: float = 0.35):
    """Sad sound, droop, then stand up again (wrong: the head was to stay down)."""
    play_sound(sound="sad")
    wait(seconds=1.2)
    set_body_pose(pitch=pitch, speed_scale=0.4)
    wait(seconds=1.0)
    stand(speed_scale=0.4)
