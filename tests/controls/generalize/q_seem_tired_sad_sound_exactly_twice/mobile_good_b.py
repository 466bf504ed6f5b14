def q_seem_tired_sad_sound_exactly_twice():
    """Dims to a faint blue, sags the head off to one side and sighs twice, staying droopy."""
    set_light(color="blue", brightness=0.2)
    pan_head(angle=-0.2, speed=0.5)
    tilt_head(angle=0.4, speed=0.4)
    play_sound(sound="sad")
    wait(seconds=2.0)
    play_sound(sound="sad")
    wait(seconds=1.5)
