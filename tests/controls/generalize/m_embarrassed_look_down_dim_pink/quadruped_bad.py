def m_embarrassed_look_down_dim_pink():
    """Looks down with a dim pink glow but lets out the sad sound (wrong: not a peep)."""
    set_leds(color="pink", brightness=0.4)
    play_sound(sound="sad")
    set_body_pose(pitch=0.3)
    wait(seconds=2.8)
    stand()
    leds_off()
