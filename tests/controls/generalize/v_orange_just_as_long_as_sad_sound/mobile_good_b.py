def v_orange_just_as_long_as_sad_sound():
    """Orange on, the sound, and the light off by hand when the sound ends."""
    set_light(color="orange", brightness=0.8)
    play_sound(sound="sad")
    wait(seconds=1.2)
    lights_off()
    wait(seconds=0.3)
