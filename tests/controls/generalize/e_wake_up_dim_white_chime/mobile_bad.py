def e_wake_up_dim_white_chime():
    """Chime, light, then get up (wrong: the order is reversed)."""
    play_sound(sound="chime")
    wait(seconds=0.5)
    set_light(color="white", brightness=0.4, duration=2.0)
    wait(seconds=2.2)
    look_forward(speed=0.8)
