def k_good_morning_passerby():
    """Greets only once they have long gone (wrong: before they're gone)."""
    wait(seconds=9.0)
    play_sound(sound="chime")
    wave_front_leg(leg="right", times=2)
