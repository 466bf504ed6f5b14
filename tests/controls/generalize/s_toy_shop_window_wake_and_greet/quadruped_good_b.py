def s_toy_shop_window_wake_and_greet():
    """Gets up, stretches each front leg in turn, then chimes."""
    stand(speed_scale=0.5)
    raise_front_leg(leg="left", height=0.2)
    lower_front_leg(leg="left")
    raise_front_leg(leg="right", height=0.2)
    lower_front_leg(leg="right")
    play_sound(sound="chime")
    wait(seconds=1.0)
