def e_wake_up_dim_white_chime():
    """Stand up, a dim white glow for two seconds, then a chime."""
    stand(speed_scale=0.5)
    set_leds(color="white", brightness=0.4)
    wait(seconds=2.0)
    leds_off()
    play_sound(sound="chime")
