def n_first_purple_second_confused_finally_shake():
    """Purple on, the confused sound, then a left-right-centre head shake."""
    set_light(color="purple")
    wait(seconds=0.5)
    play_sound(sound="confused")
    wait(seconds=1.0)
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    pan_head(angle=0.0)
