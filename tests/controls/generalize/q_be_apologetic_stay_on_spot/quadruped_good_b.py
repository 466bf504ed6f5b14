def q_be_apologetic_stay_on_spot():
    """Sits down sheepishly for a moment, then gets back up."""
    sit(speed_scale=0.5)
    wait(seconds=1.0)
    stand()
