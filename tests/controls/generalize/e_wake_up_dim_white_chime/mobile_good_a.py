def e_wake_up_dim_white_chime():
    """Head up, a dim white glow for two seconds, then a chime."""
    look_forward(speed=0.8)
    set_light(color="white", brightness=0.4)
    wait(seconds=2.0)
    lights_off()
    play_sound(sound="chime")
