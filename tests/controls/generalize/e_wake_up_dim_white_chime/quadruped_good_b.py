def e_wake_up_dim_white_chime():
    """Sit up first, then stand, glow softly with a timed light, chime once it is out."""
    sit(speed_scale=0.4)
    stand(speed_scale=0.4)
    set_leds(color="white", pattern="solid", brightness=0.3, duration=2.2)
    wait(seconds=2.5)
    play_sound(sound="chime")
    wait(seconds=0.5)
