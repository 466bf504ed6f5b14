def e_wake_up_dim_white_chime():
    """Stand up and glow at full brightness (wrong: not dim), then chime."""
    stand(speed_scale=0.5)
    set_leds(color="white", brightness=1.0)
    wait(seconds=2.0)
    leds_off()
    play_sound(sound="chime")
