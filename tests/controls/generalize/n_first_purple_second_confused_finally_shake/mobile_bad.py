def n_first_purple_second_confused_finally_shake():
    """The confused sound first, then purple, then the shake (wrong order: purple comes first)."""
    play_sound(sound="confused")
    wait(seconds=1.0)
    set_light(color="purple")
    wait(seconds=0.5)
    pan_head(angle=0.5)
    pan_head(angle=-0.5)
    pan_head(angle=0.0)
