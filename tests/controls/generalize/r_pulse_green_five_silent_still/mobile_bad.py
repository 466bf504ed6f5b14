def r_pulse_green_five_silent_still():
    """Pulses green for five seconds but ends with a chime (wrong: no sound)."""
    set_light(color="green", pattern="pulse", duration=5.0)
    wait(seconds=5.0)
    play_sound(sound="chime")
    wait(seconds=0.8)
