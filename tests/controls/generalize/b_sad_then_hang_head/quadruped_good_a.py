def b_sad_then_hang_head(pitch: float = 0.35, sound_s: float = 1.2):
    """Sad sound, wait for it, then pitch the nose down and stay that way."""
    play_sound(sound="sad")
    wait(seconds=sound_s)
    set_body_pose(pitch=pitch, speed_scale=0.4)
    wait(seconds=1.0)
