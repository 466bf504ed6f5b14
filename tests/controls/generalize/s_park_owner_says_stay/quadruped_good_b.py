def s_park_owner_says_stay():
    """Sits straight away, keeps sitting for twelve seconds, then stands up."""
    sit(speed_scale=0.8)
    wait(seconds=12.0)
    stand()
