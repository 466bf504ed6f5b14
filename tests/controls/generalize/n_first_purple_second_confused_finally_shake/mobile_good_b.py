def n_first_purple_second_confused_finally_shake():
    """A pulsing purple, the confused sound, and a shake started while the sound trails off."""
    set_light(color="purple", pattern="pulse", brightness=0.8)
    wait(seconds=1.0)
    play_sound(sound="confused")
    wait(seconds=0.3)
    for i in range(2):
        pan_head(angle=0.4, speed=2.0)
        pan_head(angle=-0.4, speed=2.0)
    look_forward()
