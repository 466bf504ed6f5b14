def b_beep_five_one_second(pitch: float = 0.1):
    """Beep five times, one second apart, dipping the body slightly with each beep like a metronome."""
    for i in range(5):
        play_sound(sound="beep")
        set_body_pose(pitch=pitch, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
        wait(seconds=0.75)
