<?xml version="1.0" encoding="UTF-8"?>
<ControlSet name="Control Set">
	<objects>
		<ControlLinear name="TRIlong.excitation">
			<is_model_control> true </is_model_control>
			<extrapolate> true </extrapolate>
			<default_min>       0.00000000000000000000 </default_min>
			<default_max>       1.00000000000000000000 </default_max>
			<filter_on> false </filter_on>
			<use_steps> false </use_steps>
			<x_nodes>
				<ControlLinearNode name="">
					<t>      -0.00000002000000343116 </t>
					<value>       0.01007432202249311700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.00833331299999651160 </t>
					<value>       0.01004425154461194600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.01666664599999645400 </t>
					<value>       0.01003337164041163100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.02499997899999639700 </t>
					<value>       0.01002704146439158100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.03333331199999634000 </t>
					<value>       0.01002289455104376700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04166664499999628300 </t>
					<value>       0.01002014235714188300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04999997799999622600 </t>
					<value>       0.01001820204076952900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.05833331099999616900 </t>
					<value>       0.01001686218366252900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.06666664399999611100 </t>
					<value>       0.01001592546381338700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.07499997699999605400 </t>
					<value>       0.01001529027362727700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.08333330999999599700 </t>
					<value>       0.01001489170507783100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09166664299999594000 </t>
					<value>       0.01001465648104903900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09999997599999588300 </t>
					<value>       0.01001455942204454800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.10833330899999583000 </t>
					<value>       0.01001456703363656100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.11666664199999577000 </t>
					<value>       0.01001464819442667200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.12499997499999571000 </t>
					<value>       0.01001477266761659400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.13333330799999565000 </t>
					<value>       0.01001491011216007300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14166664099999560000 </t>
					<value>       0.01001503262370272200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14999997399999554000 </t>
					<value>       0.01001511308740328500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.15833330699999548000 </t>
					<value>       0.01001513168763348100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.16666663999999543000 </t>
					<value>       0.01001507448249540400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.17499997299999537000 </t>
					<value>       0.01001493723129535100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.18333330599999531000 </t>
					<value>       0.01001472456868926000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19166663899999525000 </t>
					<value>       0.01001444794692389400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19999997199999520000 </t>
					<value>       0.01001412386395935900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.20833330499999514000 </t>
					<value>       0.01001377281465873000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.21666663799999508000 </t>
					<value>       0.01001342760166118300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.22499997099999502000 </t>
					<value>       0.01001305740179718600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.23333330399999497000 </t>
					<value>       0.01001270308105222500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24166663699999491000 </t>
					<value>       0.01001237287181059100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24999996999999485000 </t>
					<value>       0.01001206962709241500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.25833330299999480000 </t>
					<value>       0.01001179569005755800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.26666663599999474000 </t>
					<value>       0.01001154873957217100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.27499996899999468000 </t>
					<value>       0.01001132964295708600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.28333330199999462000 </t>
					<value>       0.01001113351742240900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29166663499999457000 </t>
					<value>       0.01001095621263215300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29999996799999451000 </t>
					<value>       0.01001079304671190600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.30833330099999445000 </t>
					<value>       0.01001064030633544800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.31666663399999440000 </t>
					<value>       0.01001049356168319700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.32499996699999434000 </t>
					<value>       0.01001034787926277100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.33333329999999428000 </t>
					<value>       0.01001020270874464900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34166663299999422000 </t>
					<value>       0.01001005525508407400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34999996599999417000 </t>
					<value>       0.01000990294358751300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.35833329899999411000 </t>
					<value>       0.01000974903145541600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.36666663199999405000 </t>
					<value>       0.01000959182682277900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.37499996499999400000 </t>
					<value>       0.01000943152125835200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.38333329799999394000 </t>
					<value>       0.01000927156597357900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39166663099999388000 </t>
					<value>       0.01000911252437375300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39999996399999382000 </t>
					<value>       0.01000895378460091800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.40833329699999377000 </t>
					<value>       0.01000879772840667200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.41666662999999371000 </t>
					<value>       0.01000864480754625800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.42499996299999365000 </t>
					<value>       0.01000849611137237000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.43333329599999360000 </t>
					<value>       0.01000837834351836000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44166662899999354000 </t>
					<value>       0.01000823277633609000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44999996199999348000 </t>
					<value>       0.01000809235820715500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.45833329499999342000 </t>
					<value>       0.01000795758375370000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.46666662799999337000 </t>
					<value>       0.01000782541684759100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.47499996099999331000 </t>
					<value>       0.01000769804365050900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.48333329399999325000 </t>
					<value>       0.01000757313965872100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49166662699999319000 </t>
					<value>       0.01000744956950419000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49999995999999314000 </t>
					<value>       0.01000732553820615800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.50833329299999308000 </t>
					<value>       0.01000720128532147700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.51666662599999302000 </t>
					<value>       0.01000707445944163000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.52499995899999297000 </t>
					<value>       0.01000694883339389200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.53333329199999291000 </t>
					<value>       0.01000682148389343700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54166662499999285000 </t>
					<value>       0.01000669223583696200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54999995799999279000 </t>
					<value>       0.01000656474485405200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.55833329099999274000 </t>
					<value>       0.01000643519176491100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.56666662399999268000 </t>
					<value>       0.01000630629641203300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.57499995699999262000 </t>
					<value>       0.01000617926981791500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.58333328999999257000 </t>
					<value>       0.01000605368775044400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59166662299999251000 </t>
					<value>       0.01000592664208474500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59999995599999245000 </t>
					<value>       0.01000580832676004800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.60833328899999239000 </t>
					<value>       0.01000569276345574100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.61666662199999234000 </t>
					<value>       0.01000558083487176400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.62499995499999228000 </t>
					<value>       0.01000547511094300500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.63333328799999222000 </t>
					<value>       0.01000537281688377300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64166662099999217000 </t>
					<value>       0.01000527536091440000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64999995399999211000 </t>
					<value>       0.01000560386311120900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.65833328699999205000 </t>
					<value>       0.01000538802161650100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.66666661999999199000 </t>
					<value>       0.01000518542060309600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.67499995299999194000 </t>
					<value>       0.01000506502127539700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.68333328599999188000 </t>
					<value>       0.01000496238496946300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69166661899999182000 </t>
					<value>       0.01000740688173087900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69999995199999177000 </t>
					<value>       0.01000483394197135500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.70833328499999171000 </t>
					<value>       0.01000478059456362500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.71666661799999165000 </t>
					<value>       0.01000468555289107200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.72499995099999159000 </t>
					<value>       0.01000471414812124100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.73333328399999154000 </t>
					<value>       0.01000463423019232500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74166661699999148000 </t>
					<value>       0.01000470393533104200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74999994999999142000 </t>
					<value>       0.01000439684226999000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.75833328299999136000 </t>
					<value>       0.01000433426249406100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.76666661599999131000 </t>
					<value>       0.01000427217273869300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.77499994899999125000 </t>
					<value>       0.01000421099814518900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.78333328199999119000 </t>
					<value>       0.01000415290149321600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79166661499999114000 </t>
					<value>       0.01000409706121874900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79999994799999108000 </t>
					<value>       0.01000404322095417400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.80833328099999102000 </t>
					<value>       0.01000400264238339400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.81666661399999096000 </t>
					<value>       0.01000397057839925600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.82499994699999091000 </t>
					<value>       0.01000394784023772900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.83333327999999085000 </t>
					<value>       0.01000393464504060300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84166661299999079000 </t>
					<value>       0.01000393150418155100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84999994599999074000 </t>
					<value>       0.01000393776528518200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.85833327899999068000 </t>
					<value>       0.01000395252188069700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.86666661199999062000 </t>
					<value>       0.01000397425152867300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.87499994499999056000 </t>
					<value>       0.01000400094370788300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.88333327799999051000 </t>
					<value>       0.01000402983755797400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89166661099999045000 </t>
					<value>       0.01000405790638182700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89999994399999039000 </t>
					<value>       0.01000408162080516200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.90833327699999034000 </t>
					<value>       0.01000409681813008700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.91666660999999028000 </t>
					<value>       0.01000410058784759500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.92499994299999022000 </t>
					<value>       0.01000408975213048400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.93333327599999016000 </t>
					<value>       0.01000406195867572400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94166660899999011000 </t>
					<value>       0.01000401649228479200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94999994199999005000 </t>
					<value>       0.01000395343940518500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.95833327499998999000 </t>
					<value>       0.01000387438410296400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.96666660799998994000 </t>
					<value>       0.01000378189486279600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.97499994099998988000 </t>
					<value>       0.01000367942996576600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.98333327399998982000 </t>
					<value>       0.01000357074630826500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99166660699998976000 </t>
					<value>       0.01000345968019207900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99999993999998971000 </t>
					<value>       0.01000334980456307600 </value>
				</ControlLinearNode>
			</x_nodes>
			<min_nodes/>
			<max_nodes/>
			<kp>     100.00000000000000000000 </kp>
			<kv>      20.00000000000000000000 </kv>
		</ControlLinear>
		<ControlLinear name="TRIlat.excitation">
			<is_model_control> true </is_model_control>
			<extrapolate> true </extrapolate>
			<default_min>       0.00000000000000000000 </default_min>
			<default_max>       1.00000000000000000000 </default_max>
			<filter_on> false </filter_on>
			<use_steps> false </use_steps>
			<x_nodes>
				<ControlLinearNode name="">
					<t>      -0.00000002000000343116 </t>
					<value>       0.01028287665394232400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.00833331299999651160 </t>
					<value>       0.01079604070382929700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.01666664599999645400 </t>
					<value>       0.01122519429006929200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.02499997899999639700 </t>
					<value>       0.01147663767540605000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.03333331199999634000 </t>
					<value>       0.01169219026694528700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04166664499999628300 </t>
					<value>       0.01201288736166621100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04999997799999622600 </t>
					<value>       0.01175809549975078400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.05833331099999616900 </t>
					<value>       0.01198791420677519600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.06666664399999611100 </t>
					<value>       0.01219275129374500600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.07499997699999605400 </t>
					<value>       0.01237068272460534400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.08333330999999599700 </t>
					<value>       0.01247876512309263100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09166664299999594000 </t>
					<value>       0.01255657065285919500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09999997599999588300 </t>
					<value>       0.01259911463905504100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.10833330899999583000 </t>
					<value>       0.01261584424972000300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.11666664199999577000 </t>
					<value>       0.01261963790872609700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.12499997499999571000 </t>
					<value>       0.01262628323911901000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.13333330799999565000 </t>
					<value>       0.01265283736101361700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14166664099999560000 </t>
					<value>       0.01271699561976839100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14999997399999554000 </t>
					<value>       0.01283835759013381300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.15833330699999548000 </t>
					<value>       0.01303597471150982700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.16666663999999543000 </t>
					<value>       0.01332574617370462500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.17499997299999537000 </t>
					<value>       0.01372002709508631500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.18333330599999531000 </t>
					<value>       0.01422462410799545100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19166663899999525000 </t>
					<value>       0.01484134724905612800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19999997199999520000 </t>
					<value>       0.01555807279382305200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.20833330499999514000 </t>
					<value>       0.01632999255288511400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.21666663799999508000 </t>
					<value>       0.01706987922896854900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.22499997099999502000 </t>
					<value>       0.01800351560955318000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.23333330399999497000 </t>
					<value>       0.01895289607198557800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24166663699999491000 </t>
					<value>       0.01989440593676826400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24999996999999485000 </t>
					<value>       0.02081619726645975500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.25833330299999480000 </t>
					<value>       0.02169860044481549900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.26666663599999474000 </t>
					<value>       0.02254331787536531500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.27499996899999468000 </t>
					<value>       0.02333345682604810000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.28333330199999462000 </t>
					<value>       0.02407696625069323500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29166663499999457000 </t>
					<value>       0.02477432867020341200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29999996799999451000 </t>
					<value>       0.02544292292930837300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.30833330099999445000 </t>
					<value>       0.02608105891196410600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.31666663399999440000 </t>
					<value>       0.02670339669493868400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.32499996699999434000 </t>
					<value>       0.02734339954108355700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.33333329999999428000 </t>
					<value>       0.02798615854777274100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34166663299999422000 </t>
					<value>       0.02865469001310987100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34999996599999417000 </t>
					<value>       0.02934957649682902100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.35833329899999411000 </t>
					<value>       0.03007999946008308900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.36666663199999405000 </t>
					<value>       0.03084374970085926300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.37499996499999400000 </t>
					<value>       0.03165106770009622900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.38333329799999394000 </t>
					<value>       0.03248474121947829400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39166663099999388000 </t>
					<value>       0.03333775317485768200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39999996399999382000 </t>
					<value>       0.03422929027636340000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.40833329699999377000 </t>
					<value>       0.03514756464323718500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.41666662999999371000 </t>
					<value>       0.03608048412615184900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.42499996299999365000 </t>
					<value>       0.03703349527271620300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.43333329599999360000 </t>
					<value>       0.03864314097287874200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44166662899999354000 </t>
					<value>       0.03963765818092554500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44999996199999348000 </t>
					<value>       0.04059840458099461800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.45833329499999342000 </t>
					<value>       0.04161162983093648300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.46666662799999337000 </t>
					<value>       0.04261979100678265500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.47499996099999331000 </t>
					<value>       0.04363421033653727000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.48333329399999325000 </t>
					<value>       0.04468895330766181600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49166662699999319000 </t>
					<value>       0.04576404139861980900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49999995999999314000 </t>
					<value>       0.04690945232613342300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.50833329299999308000 </t>
					<value>       0.04862584909059856900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.51666662599999302000 </t>
					<value>       0.05008979167528115900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.52499995899999297000 </t>
					<value>       0.05163070977314095800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.53333329199999291000 </t>
					<value>       0.05326893521231019400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54166662499999285000 </t>
					<value>       0.05504513567336673900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54999995799999279000 </t>
					<value>       0.05680156452979669100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.55833329099999274000 </t>
					<value>       0.05867843806360810400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.56666662399999268000 </t>
					<value>       0.06065914225424925300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.57499995699999262000 </t>
					<value>       0.06274070390288931400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.58333328999999257000 </t>
					<value>       0.06491619477109313000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59166662299999251000 </t>
					<value>       0.06770883328979546100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59999995599999245000 </t>
					<value>       0.06983490916163333200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.60833328899999239000 </t>
					<value>       0.07212647280011465200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.61666662199999234000 </t>
					<value>       0.07449444073840774700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.62499995499999228000 </t>
					<value>       0.07687724656773087300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.63333328799999222000 </t>
					<value>       0.07928763322772466900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64166662099999217000 </t>
					<value>       0.08169335884504262700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64999995399999211000 </t>
					<value>       0.08471998330370175700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.65833328699999205000 </t>
					<value>       0.08704710995552265900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.66666661999999199000 </t>
					<value>       0.08938982344393933700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.67499995299999194000 </t>
					<value>       0.09185295963783876600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.68333328599999188000 </t>
					<value>       0.09435425815586411000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69166661899999182000 </t>
					<value>       0.09693577557609825400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69999995199999177000 </t>
					<value>       0.09892892479886779300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.70833328499999171000 </t>
					<value>       0.10074619664097913000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.71666661799999165000 </t>
					<value>       0.10272761046787451000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.72499995099999159000 </t>
					<value>       0.10490496070518793000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.73333328399999154000 </t>
					<value>       0.10720864715457983000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74166661699999148000 </t>
					<value>       0.10972028801261617000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74999994999999142000 </t>
					<value>       0.11234774498145170000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.75833328299999136000 </t>
					<value>       0.11508853695442849000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.76666661599999131000 </t>
					<value>       0.11791077449071126000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.77499994899999125000 </t>
					<value>       0.12075561929472209000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.78333328199999119000 </t>
					<value>       0.12357294628684601000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79166661499999114000 </t>
					<value>       0.12629073621951478000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79999994799999108000 </t>
					<value>       0.12877476409586217000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.80833328099999102000 </t>
					<value>       0.13114368028877091000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.81666661399999096000 </t>
					<value>       0.13325725091539073000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.82499994699999091000 </t>
					<value>       0.13508184700778003000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.83333327999999085000 </t>
					<value>       0.13660441700864606000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84166661299999079000 </t>
					<value>       0.13781291626384068000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84999994599999074000 </t>
					<value>       0.13873071364158407000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.85833327899999068000 </t>
					<value>       0.13940052564772687000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.86666661199999062000 </t>
					<value>       0.13988102218197468000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.87499994499999056000 </t>
					<value>       0.14024904404917909000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.88333327799999051000 </t>
					<value>       0.14059563726422528000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89166661099999045000 </t>
					<value>       0.14101636681280921000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89999994399999039000 </t>
					<value>       0.14161956019289179000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.90833327699999034000 </t>
					<value>       0.14251900565726341000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.91666660999999028000 </t>
					<value>       0.14379095113237797000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.92499994299999022000 </t>
					<value>       0.14552576956163124000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.93333327599999016000 </t>
					<value>       0.14779860666324862000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94166660899999011000 </t>
					<value>       0.15065063240096588000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94999994199999005000 </t>
					<value>       0.15410431591617268000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.95833327499998999000 </t>
					<value>       0.15814786705199133000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.96666660799998994000 </t>
					<value>       0.16273794225244975000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.97499994099998988000 </t>
					<value>       0.16779533532466809000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.98333327399998982000 </t>
					<value>       0.17320723481171343000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99166660699998976000 </t>
					<value>       0.17882929150035565000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99999993999998971000 </t>
					<value>       0.18449249284165956000 </value>
				</ControlLinearNode>
			</x_nodes>
			<min_nodes/>
			<max_nodes/>
			<kp>     100.00000000000000000000 </kp>
			<kv>      20.00000000000000000000 </kv>
		</ControlLinear>
		<ControlLinear name="TRImed.excitation">
			<is_model_control> true </is_model_control>
			<extrapolate> true </extrapolate>
			<default_min>       0.00000000000000000000 </default_min>
			<default_max>       1.00000000000000000000 </default_max>
			<filter_on> false </filter_on>
			<use_steps> false </use_steps>
			<x_nodes>
				<ControlLinearNode name="">
					<t>      -0.00000002000000343116 </t>
					<value>       0.01030018673360327600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.00833331299999651160 </t>
					<value>       0.01081188245410921000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.01666664599999645400 </t>
					<value>       0.01122997049822354300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.02499997899999639700 </t>
					<value>       0.01146795276739312500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.03333331199999634000 </t>
					<value>       0.01166832729289975200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04166664499999628300 </t>
					<value>       0.01197384303672618600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04999997799999622600 </t>
					<value>       0.01169738815099753200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.05833331099999616900 </t>
					<value>       0.01191174314300532400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.06666664399999611100 </t>
					<value>       0.01210492459906305000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.07499997699999605400 </t>
					<value>       0.01227405122018330000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.08333330999999599700 </t>
					<value>       0.01224185152194462400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09166664299999594000 </t>
					<value>       0.01230967197273697400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09999997599999588300 </t>
					<value>       0.01234784926266557600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.10833330899999583000 </t>
					<value>       0.01236298507471696500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.11666664199999577000 </t>
					<value>       0.01236579028574872800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.12499997499999571000 </t>
					<value>       0.01237142283302424000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.13333330799999565000 </t>
					<value>       0.01239459163032283200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14166664099999560000 </t>
					<value>       0.01245058622105814200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14999997399999554000 </t>
					<value>       0.01255191970273769300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.15833330699999548000 </t>
					<value>       0.01271922657961701400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.16666663999999543000 </t>
					<value>       0.01296218452701315900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.17499997299999537000 </t>
					<value>       0.01328979871750463400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.18333330599999531000 </t>
					<value>       0.01371257001282056400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19166663899999525000 </t>
					<value>       0.01422535799617876700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19999997199999520000 </t>
					<value>       0.01483062892864161300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.20833330499999514000 </t>
					<value>       0.01553667841454004800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.21666663799999508000 </t>
					<value>       0.01649602679224110300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.22499997099999502000 </t>
					<value>       0.01732240148590757200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.23333330399999497000 </t>
					<value>       0.01816464936104296800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24166663699999491000 </t>
					<value>       0.01900447323599440200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24999996999999485000 </t>
					<value>       0.01982630420275442700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.25833330299999480000 </t>
					<value>       0.02062320843546568800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.26666663599999474000 </t>
					<value>       0.02138727092222110800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.27499996899999468000 </t>
					<value>       0.02210541225865186900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.28333330199999462000 </t>
					<value>       0.02278317834140905100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29166663499999457000 </t>
					<value>       0.02342935738948478600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29999996799999451000 </t>
					<value>       0.02404511932059449600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.30833330099999445000 </t>
					<value>       0.02464217448274968000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.31666663399999440000 </t>
					<value>       0.02522199727510699900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.32499996699999434000 </t>
					<value>       0.02582305621970265600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.33333329999999428000 </t>
					<value>       0.02642948734392739800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34166663299999422000 </t>
					<value>       0.02706262173701892000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34999996599999417000 </t>
					<value>       0.02771956411923725400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.35833329899999411000 </t>
					<value>       0.02841528977067490900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.36666663199999405000 </t>
					<value>       0.02914523492169245700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.37499996499999400000 </t>
					<value>       0.02991771033524421400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.38333329799999394000 </t>
					<value>       0.03071694725934761800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39166663099999388000 </t>
					<value>       0.03153695507162514900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39999996399999382000 </t>
					<value>       0.03239536532328544900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.40833329699999377000 </t>
					<value>       0.03328082885435507800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.41666662999999371000 </t>
					<value>       0.03418253000506896900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.42499996299999365000 </t>
					<value>       0.03510579466858043700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.43333329599999360000 </t>
					<value>       0.03679183401028517100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44166662899999354000 </t>
					<value>       0.03773691083844174500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44999996199999348000 </t>
					<value>       0.03864586210969830200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.45833329499999342000 </t>
					<value>       0.03961492756249276200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.46666662799999337000 </t>
					<value>       0.04057755475812315600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.47499996099999331000 </t>
					<value>       0.04155278376715201100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.48333329399999325000 </t>
					<value>       0.04257095101899871500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49166662699999319000 </t>
					<value>       0.04361332911697106400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49999995999999314000 </t>
					<value>       0.04472765938462190000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.50833329299999308000 </t>
					<value>       0.04640195275585631100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.51666662599999302000 </t>
					<value>       0.04782565222316205500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.52499995899999297000 </t>
					<value>       0.04932632856518135600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.53333329199999291000 </t>
					<value>       0.05092235322245024200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54166662499999285000 </t>
					<value>       0.05265286446095113900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54999995799999279000 </t>
					<value>       0.05436632328059841400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.55833329099999274000 </t>
					<value>       0.05619738842278848600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.56666662399999268000 </t>
					<value>       0.05813002297032796000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.57499995699999262000 </t>
					<value>       0.06016146136720120600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.58333328999999257000 </t>
					<value>       0.06228499491475982000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59166662299999251000 </t>
					<value>       0.06500346962965072900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59999995599999245000 </t>
					<value>       0.06708310930272774800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.60833328899999239000 </t>
					<value>       0.06932420528961302800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.61666662199999234000 </t>
					<value>       0.07164076357378770800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.62499995499999228000 </t>
					<value>       0.07397346646167776700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.63333328799999222000 </t>
					<value>       0.07633458551902822000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64166662099999217000 </t>
					<value>       0.07869296702733616400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64999995399999211000 </t>
					<value>       0.08158411089904306400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.65833328699999205000 </t>
					<value>       0.08388917505032676700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.66666661999999199000 </t>
					<value>       0.08619171484223492300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.67499995299999194000 </t>
					<value>       0.08862956029080895600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.68333328599999188000 </t>
					<value>       0.09108829915548530300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69166661899999182000 </t>
					<value>       0.09370123871787058900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69999995199999177000 </t>
					<value>       0.09559107382368559100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.70833328499999171000 </t>
					<value>       0.09737032678091660200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.71666661799999165000 </t>
					<value>       0.09935565745071912900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.72499995099999159000 </t>
					<value>       0.10149895908038521000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.73333328399999154000 </t>
					<value>       0.10375212999565010000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74166661699999148000 </t>
					<value>       0.10624361891281407000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74999994999999142000 </t>
					<value>       0.10887297429431718000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.75833328299999136000 </t>
					<value>       0.11157223304474208000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.76666661599999131000 </t>
					<value>       0.11435150904593284000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.77499994899999125000 </t>
					<value>       0.11715347231684721000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.78333328199999119000 </t>
					<value>       0.11992955918196958000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79166661499999114000 </t>
					<value>       0.12260931968836812000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79999994799999108000 </t>
					<value>       0.12506266432218352000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.80833328099999102000 </t>
					<value>       0.12740448813143435000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.81666661399999096000 </t>
					<value>       0.12949823031671562000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.82499994699999091000 </t>
					<value>       0.13131089220243328000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.83333327999999085000 </t>
					<value>       0.13282936981089635000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84166661299999079000 </t>
					<value>       0.13404168521981161000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84999994599999074000 </t>
					<value>       0.13497017034684133000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.85833327899999068000 </t>
					<value>       0.13565608150025285000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.86666661199999062000 </t>
					<value>       0.13615621253549995000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.87499994499999056000 </t>
					<value>       0.13654515036308659000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.88333327799999051000 </t>
					<value>       0.13691135406228513000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89166661099999045000 </t>
					<value>       0.13734779019748164000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89999994399999039000 </t>
					<value>       0.13795993459398459000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.90833327699999034000 </t>
					<value>       0.13885864161198355000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.91666660999999028000 </t>
					<value>       0.14011827773925320000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.92499994299999022000 </t>
					<value>       0.14182700688349367000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.93333327599999016000 </t>
					<value>       0.14405820234380118000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94166660899999011000 </t>
					<value>       0.14685215136081498000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94999994199999005000 </t>
					<value>       0.15023092686184983000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.95833327499998999000 </t>
					<value>       0.15418322895245820000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.96666660799998994000 </t>
					<value>       0.15866701525847529000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.97499994099998988000 </t>
					<value>       0.16360531067525386000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.98333327399998982000 </t>
					<value>       0.16888841125930798000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99166660699998976000 </t>
					<value>       0.17437591048369397000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99999993999998971000 </t>
					<value>       0.17990340754357845000 </value>
				</ControlLinearNode>
			</x_nodes>
			<min_nodes/>
			<max_nodes/>
			<kp>     100.00000000000000000000 </kp>
			<kv>      20.00000000000000000000 </kv>
		</ControlLinear>
		<ControlLinear name="BIClong.excitation">
			<is_model_control> true </is_model_control>
			<extrapolate> true </extrapolate>
			<default_min>       0.00000000000000000000 </default_min>
			<default_max>       1.00000000000000000000 </default_max>
			<filter_on> false </filter_on>
			<use_steps> false </use_steps>
			<x_nodes>
				<ControlLinearNode name="">
					<t>      -0.00000002000000343116 </t>
					<value>       0.02398821623887295600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.00833331299999651160 </t>
					<value>       0.03974280811324566700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.01666664599999645400 </t>
					<value>       0.05510665457565579900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.02499997899999639700 </t>
					<value>       0.06965248087009150200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.03333331199999634000 </t>
					<value>       0.08297361079511295100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04166664499999628300 </t>
					<value>       0.09477470169276217000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04999997799999622600 </t>
					<value>       0.10504259317971096000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.05833331099999616900 </t>
					<value>       0.11333299568163561000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.06666664399999611100 </t>
					<value>       0.11975825820130595000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.07499997699999605400 </t>
					<value>       0.12436765674125530000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.08333330999999599700 </t>
					<value>       0.12775063078586615000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09166664299999594000 </t>
					<value>       0.12917382024224541000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09999997599999588300 </t>
					<value>       0.12934407372374235000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.10833330899999583000 </t>
					<value>       0.12854427850729530000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.11666664199999577000 </t>
					<value>       0.12707573754529761000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.12499997499999571000 </t>
					<value>       0.12523862417533965000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.13333330799999565000 </t>
					<value>       0.12331666912406478000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14166664099999560000 </t>
					<value>       0.12155434086610237000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14999997399999554000 </t>
					<value>       0.12015816636433750000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.15833330699999548000 </t>
					<value>       0.11927404957963687000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.16666663999999543000 </t>
					<value>       0.11899447884715240000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.17499997299999537000 </t>
					<value>       0.11935309032434487000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.18333330599999531000 </t>
					<value>       0.12033030182312221000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19166663899999525000 </t>
					<value>       0.12186571435084061000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19999997199999520000 </t>
					<value>       0.12386182105166736000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.20833330499999514000 </t>
					<value>       0.12618526988669465000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.21666663799999508000 </t>
					<value>       0.12859548449901603000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.22499997099999502000 </t>
					<value>       0.13126801297041843000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.23333330399999497000 </t>
					<value>       0.13390160595821690000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24166663699999491000 </t>
					<value>       0.13639830397003447000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24999996999999485000 </t>
					<value>       0.13869006032321882000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.25833330299999480000 </t>
					<value>       0.14072299595971219000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.26666663599999474000 </t>
					<value>       0.14249588767979601000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.27499996899999468000 </t>
					<value>       0.14397783142944487000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.28333330199999462000 </t>
					<value>       0.14520974807467527000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29166663499999457000 </t>
					<value>       0.14622404037696887000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29999996799999451000 </t>
					<value>       0.14708543672770366000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.30833330099999445000 </t>
					<value>       0.14782660419478802000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.31666663399999440000 </t>
					<value>       0.14851222767766276000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.32499996699999434000 </t>
					<value>       0.14920859379671181000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.33333329999999428000 </t>
					<value>       0.14993002512785203000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34166663299999422000 </t>
					<value>       0.15071602512526350000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34999996599999417000 </t>
					<value>       0.15159408023419629000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.35833329899999411000 </t>
					<value>       0.15255332658376788000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.36666663199999405000 </t>
					<value>       0.15360260178513119000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.37499996499999400000 </t>
					<value>       0.15474527981727565000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.38333329799999394000 </t>
					<value>       0.15593134126124014000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39166663099999388000 </t>
					<value>       0.15715552669050065000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39999996399999382000 </t>
					<value>       0.15842261536591004000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.40833329699999377000 </t>
					<value>       0.15969339883236827000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.41666662999999371000 </t>
					<value>       0.16096487743648716000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.42499996299999365000 </t>
					<value>       0.16221011421881662000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.43333329599999360000 </t>
					<value>       0.16283376055539689000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44166662899999354000 </t>
					<value>       0.16401079791153561000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44999996199999348000 </t>
					<value>       0.16516523498278846000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.45833329499999342000 </t>
					<value>       0.16628029032646888000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.46666662799999337000 </t>
					<value>       0.16742547942775501000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.47499996099999331000 </t>
					<value>       0.16855124791115597000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.48333329399999325000 </t>
					<value>       0.16968291055466597000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49166662699999319000 </t>
					<value>       0.17085187549896338000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49999995999999314000 </t>
					<value>       0.17208059791349331000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.50833329299999308000 </t>
					<value>       0.17300275733191334000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.51666662599999302000 </t>
					<value>       0.17425326320798906000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.52499995899999297000 </t>
					<value>       0.17550896046166781000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.53333329199999291000 </t>
					<value>       0.17684392499915860000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54166662499999285000 </t>
					<value>       0.17823873121717365000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54999995799999279000 </t>
					<value>       0.17970967898957882000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.55833329099999274000 </t>
					<value>       0.18127302316422303000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.56666662399999268000 </t>
					<value>       0.18285109654040255000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.57499995699999262000 </t>
					<value>       0.18439822904966327000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.58333328999999257000 </t>
					<value>       0.18593499770288205000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59166662299999251000 </t>
					<value>       0.18707573066126901000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59999995599999245000 </t>
					<value>       0.18862009998555046000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.60833328899999239000 </t>
					<value>       0.19003747120993367000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.61666662199999234000 </t>
					<value>       0.19131903083045693000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.62499995499999228000 </t>
					<value>       0.19242420814346339000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.63333328799999222000 </t>
					<value>       0.19342640321905943000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64166662099999217000 </t>
					<value>       0.19429013761544900000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64999995399999211000 </t>
					<value>       0.19468710545810983000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.65833328699999205000 </t>
					<value>       0.19534803633115466000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.66666661999999199000 </t>
					<value>       0.19592029235486855000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.67499995299999194000 </t>
					<value>       0.19639118084360599000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.68333328599999188000 </t>
					<value>       0.19686796201545617000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69166661899999182000 </t>
					<value>       0.19737017800325202000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69999995199999177000 </t>
					<value>       0.19790939244928812000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.70833328499999171000 </t>
					<value>       0.19859449399655088000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.71666661799999165000 </t>
					<value>       0.19940622978963590000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.72499995099999159000 </t>
					<value>       0.20039483902303007000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.73333328399999154000 </t>
					<value>       0.20160795794228784000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74166661699999148000 </t>
					<value>       0.20299397751730178000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74999994999999142000 </t>
					<value>       0.20457849801729203000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.75833328299999136000 </t>
					<value>       0.20634036675070822000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.76666661599999131000 </t>
					<value>       0.20821337578196933000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.77499994899999125000 </t>
					<value>       0.21013723708593141000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.78333328199999119000 </t>
					<value>       0.21202902740620838000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79166661499999114000 </t>
					<value>       0.21380566461185413000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79999994799999108000 </t>
					<value>       0.21540822532874421000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.80833328099999102000 </t>
					<value>       0.21665804414903944000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.81666661399999096000 </t>
					<value>       0.21751649590114724000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.82499994699999091000 </t>
					<value>       0.21791414877220655000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.83333327999999085000 </t>
					<value>       0.21780630926725425000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84166661299999079000 </t>
					<value>       0.21717420466792370000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84999994599999074000 </t>
					<value>       0.21603703371369701000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.85833327899999068000 </t>
					<value>       0.21444590191033103000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.86666661199999062000 </t>
					<value>       0.21249329137939071000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.87499994499999056000 </t>
					<value>       0.21029997694687824000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.88333327799999051000 </t>
					<value>       0.20802482018238191000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89166661099999045000 </t>
					<value>       0.20583687097449735000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89999994399999039000 </t>
					<value>       0.20392795554325166000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.90833327699999034000 </t>
					<value>       0.20249767687939232000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.91666660999999028000 </t>
					<value>       0.20170672936517042000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.92499994299999022000 </t>
					<value>       0.20172295304185112000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.93333327599999016000 </t>
					<value>       0.20268493818909875000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94166660899999011000 </t>
					<value>       0.20468547235951065000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94999994199999005000 </t>
					<value>       0.20778455820010180000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.95833327499998999000 </t>
					<value>       0.21199166233238734000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.96666660799998994000 </t>
					<value>       0.21727325401192912000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.97499994099998988000 </t>
					<value>       0.22354827119033857000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.98333327399998982000 </t>
					<value>       0.23069321319900646000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99166660699998976000 </t>
					<value>       0.23854543265868758000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99999993999998971000 </t>
					<value>       0.24690994068939218000 </value>
				</ControlLinearNode>
			</x_nodes>
			<min_nodes/>
			<max_nodes/>
			<kp>     100.00000000000000000000 </kp>
			<kv>      20.00000000000000000000 </kv>
		</ControlLinear>
		<ControlLinear name="BICshort.excitation">
			<is_model_control> true </is_model_control>
			<extrapolate> true </extrapolate>
			<default_min>       0.00000000000000000000 </default_min>
			<default_max>       1.00000000000000000000 </default_max>
			<filter_on> false </filter_on>
			<use_steps> false </use_steps>
			<x_nodes>
				<ControlLinearNode name="">
					<t>      -0.00000002000000343116 </t>
					<value>       0.01196129812250587200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.00833331299999651160 </t>
					<value>       0.01460581895032951600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.01666664599999645400 </t>
					<value>       0.01727506993911935900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.02499997899999639700 </t>
					<value>       0.01985994291758513800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.03333331199999634000 </t>
					<value>       0.02245217379236672300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04166664499999628300 </t>
					<value>       0.02497696631115905300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04999997799999622600 </t>
					<value>       0.02657803532471837000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.05833331099999616900 </t>
					<value>       0.02841216407485902900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.06666664399999611100 </t>
					<value>       0.02985190623197099900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.07499997699999605400 </t>
					<value>       0.03087229474623882200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.08333330999999599700 </t>
					<value>       0.02967940173062664700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09166664299999594000 </t>
					<value>       0.02991622406913615700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09999997599999588300 </t>
					<value>       0.02985371320719557000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.10833330899999583000 </t>
					<value>       0.02955919751929529000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.11666664199999577000 </t>
					<value>       0.02910380504136527900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.12499997499999571000 </t>
					<value>       0.02855787400716436000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.13333330799999565000 </t>
					<value>       0.02798492052223604600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14166664099999560000 </t>
					<value>       0.02743567496936364200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14999997399999554000 </t>
					<value>       0.02694543461786662300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.15833330699999548000 </t>
					<value>       0.02654794475240611000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.16666663999999543000 </t>
					<value>       0.02625657804845996100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.17499997299999537000 </t>
					<value>       0.02607802819430304200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.18333330599999531000 </t>
					<value>       0.02601421824976358300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19166663899999525000 </t>
					<value>       0.02604624346234294500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19999997199999520000 </t>
					<value>       0.02616089064218116500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.20833330499999514000 </t>
					<value>       0.02639696938929932500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.21666663799999508000 </t>
					<value>       0.02717246877869913800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.22499997099999502000 </t>
					<value>       0.02726193964194254700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.23333330399999497000 </t>
					<value>       0.02736507515442599200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24166663699999491000 </t>
					<value>       0.02746693704280181800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24999996999999485000 </t>
					<value>       0.02751965406957100600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.25833330299999480000 </t>
					<value>       0.02755065391307727100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.26666663599999474000 </t>
					<value>       0.02750995971350117900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.27499996899999468000 </t>
					<value>       0.02741509052832050200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.28333330199999462000 </t>
					<value>       0.02726582877743406000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29166663499999457000 </t>
					<value>       0.02709254890780610900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29999996799999451000 </t>
					<value>       0.02685954615131493400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.30833330099999445000 </t>
					<value>       0.02662255688082956800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.31666663399999440000 </t>
					<value>       0.02634580935497886700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.32499996699999434000 </t>
					<value>       0.02606294204852732300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.33333329999999428000 </t>
					<value>       0.02577358343338832100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34166663299999422000 </t>
					<value>       0.02547770852155561600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34999996599999417000 </t>
					<value>       0.02515833181714807000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.35833329899999411000 </t>
					<value>       0.02485237476230194000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.36666663199999405000 </t>
					<value>       0.02454115049662620000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.37499996499999400000 </t>
					<value>       0.02421483424738335400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.38333329799999394000 </t>
					<value>       0.02386695145812397400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39166663099999388000 </t>
					<value>       0.02350827975427288400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39999996399999382000 </t>
					<value>       0.02312517941370831700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.40833329699999377000 </t>
					<value>       0.02270901672008418200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.41666662999999371000 </t>
					<value>       0.02227467219393885000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.42499996299999365000 </t>
					<value>       0.02182881573271824200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.43333329599999360000 </t>
					<value>       0.02369489724005990200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44166662899999354000 </t>
					<value>       0.02318208808235545900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44999996199999348000 </t>
					<value>       0.02252611404163155200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.45833329499999342000 </t>
					<value>       0.02191675235743579700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.46666662799999337000 </t>
					<value>       0.02115952180091563300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.47499996099999331000 </t>
					<value>       0.02034916943719927400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.48333329399999325000 </t>
					<value>       0.01950038049105100700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49166662699999319000 </t>
					<value>       0.01855224160262182100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49999995999999314000 </t>
					<value>       0.01744818803947471200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.50833329299999308000 </t>
					<value>       0.01773005412972004600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.51666662599999302000 </t>
					<value>       0.01693574405539005600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.52499995899999297000 </t>
					<value>       0.01622535882295272900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.53333329199999291000 </t>
					<value>       0.01551077446610176300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54166662499999285000 </t>
					<value>       0.01488149199507741000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54999995799999279000 </t>
					<value>       0.01404021707318433100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.55833329099999274000 </t>
					<value>       0.01320365857713139800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.56666662399999268000 </t>
					<value>       0.01245890287129235500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.57499995699999262000 </t>
					<value>       0.01185185286941555500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.58333328999999257000 </t>
					<value>       0.01131974477475554400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59166662299999251000 </t>
					<value>       0.01237096175698708600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59999995599999245000 </t>
					<value>       0.01151635582362650300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.60833328899999239000 </t>
					<value>       0.01101679579361535700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.61666662199999234000 </t>
					<value>       0.01070857414118869500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.62499995499999228000 </t>
					<value>       0.01054249833164143400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.63333328799999222000 </t>
					<value>       0.01041020711160841800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64166662099999217000 </t>
					<value>       0.01031288233054884200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64999995399999211000 </t>
					<value>       0.01164914990611302400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.65833328699999205000 </t>
					<value>       0.01141680996500525800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.66666661999999199000 </t>
					<value>       0.01115978332401851300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.67499995299999194000 </t>
					<value>       0.01109830471458599300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.68333328599999188000 </t>
					<value>       0.01092874476755445500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69166661899999182000 </t>
					<value>       0.01077473404121969200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69999995199999177000 </t>
					<value>       0.01075563948616447100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.70833328499999171000 </t>
					<value>       0.01063420720235087000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.71666661799999165000 </t>
					<value>       0.01061454490952542400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.72499995099999159000 </t>
					<value>       0.01061613462770658400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.73333328399999154000 </t>
					<value>       0.01051179459742566900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74166661699999148000 </t>
					<value>       0.01055248504309527200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74999994999999142000 </t>
					<value>       0.01056598633342423700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.75833328299999136000 </t>
					<value>       0.01051983164707767800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.76666661599999131000 </t>
					<value>       0.01048979755746487800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.77499994899999125000 </t>
					<value>       0.01045424365558402100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.78333328199999119000 </t>
					<value>       0.01042901339433172800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79166661499999114000 </t>
					<value>       0.01038547847822649700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79999994799999108000 </t>
					<value>       0.01016522140903886000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.80833328099999102000 </t>
					<value>       0.01015071680647467100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.81666661399999096000 </t>
					<value>       0.01013746788856838100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.82499994699999091000 </t>
					<value>       0.01012827753565203300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.83333327999999085000 </t>
					<value>       0.01011758505281912600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84166661299999079000 </t>
					<value>       0.01011319310623269400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84999994599999074000 </t>
					<value>       0.01010563921959005200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.85833327899999068000 </t>
					<value>       0.01010160639083670900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.86666661199999062000 </t>
					<value>       0.01009577928230436300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.87499994499999056000 </t>
					<value>       0.01009363881722737500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.88333327799999051000 </t>
					<value>       0.01008831450372739800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89166661099999045000 </t>
					<value>       0.01008312058647119500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89999994399999039000 </t>
					<value>       0.01007833469840605700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.90833327699999034000 </t>
					<value>       0.01007381756134369600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.91666660999999028000 </t>
					<value>       0.01006964601901367200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.92499994299999022000 </t>
					<value>       0.01006432038285571600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.93333327599999016000 </t>
					<value>       0.01005972846305536000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94166660899999011000 </t>
					<value>       0.01005598655824440500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94999994199999005000 </t>
					<value>       0.01005145569222329200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.95833327499998999000 </t>
					<value>       0.01004786298259696000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.96666660799998994000 </t>
					<value>       0.01004448188817925700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.97499994099998988000 </t>
					<value>       0.01004175841797900300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.98333327399998982000 </t>
					<value>       0.01003961125976904200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99166660699998976000 </t>
					<value>       0.01003772776023034700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99999993999998971000 </t>
					<value>       0.01003620081068003400 </value>
				</ControlLinearNode>
			</x_nodes>
			<min_nodes/>
			<max_nodes/>
			<kp>     100.00000000000000000000 </kp>
			<kv>      20.00000000000000000000 </kv>
		</ControlLinear>
		<ControlLinear name="BRA.excitation">
			<is_model_control> true </is_model_control>
			<extrapolate> true </extrapolate>
			<default_min>       0.00000000000000000000 </default_min>
			<default_max>       1.00000000000000000000 </default_max>
			<filter_on> false </filter_on>
			<use_steps> false </use_steps>
			<x_nodes>
				<ControlLinearNode name="">
					<t>      -0.00000002000000343116 </t>
					<value>       0.01144788052536348900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.00833331299999651160 </t>
					<value>       0.01147451486320036000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.01666664599999645400 </t>
					<value>       0.01140150774541347200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.02499997899999639700 </t>
					<value>       0.01115283940657165900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.03333331199999634000 </t>
					<value>       0.01087956575161890700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04166664499999628300 </t>
					<value>       0.01076005746434348900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.04999997799999622600 </t>
					<value>       0.01013918955947048500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.05833331099999616900 </t>
					<value>       0.01005237461943969000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.06666664399999611100 </t>
					<value>       0.01000730745832989800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.07499997699999605400 </t>
					<value>       0.01000032457404874400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.08333330999999599700 </t>
					<value>       0.01026094762861073600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09166664299999594000 </t>
					<value>       0.01025888690003332700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.09999997599999588300 </t>
					<value>       0.01025930263869977200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.10833330899999583000 </t>
					<value>       0.01026020573090023800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.11666664199999577000 </t>
					<value>       0.01026070002611970300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.12499997499999571000 </t>
					<value>       0.01026125890512626300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.13333330799999565000 </t>
					<value>       0.01026119860875358700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14166664099999560000 </t>
					<value>       0.01025979786475866200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.14999997399999554000 </t>
					<value>       0.01025310882628276000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.15833330699999548000 </t>
					<value>       0.01024481447314288900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.16666663999999543000 </t>
					<value>       0.01023312158584176700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.17499997299999537000 </t>
					<value>       0.01021907082360437800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.18333330599999531000 </t>
					<value>       0.01020596555382542700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19166663899999525000 </t>
					<value>       0.01019198805766786300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.19999997199999520000 </t>
					<value>       0.01018035317066046300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.20833330499999514000 </t>
					<value>       0.01014105768833605700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.21666663799999508000 </t>
					<value>       0.01000769228021292300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.22499997099999502000 </t>
					<value>       0.01007304480073249200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.23333330399999497000 </t>
					<value>       0.01011873630750165800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24166663699999491000 </t>
					<value>       0.01013947135279609800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.24999996999999485000 </t>
					<value>       0.01015489630803458100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.25833330299999480000 </t>
					<value>       0.01015137685165360200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.26666663599999474000 </t>
					<value>       0.01015270131817488600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.27499996899999468000 </t>
					<value>       0.01015002791055081600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.28333330199999462000 </t>
					<value>       0.01014647888671557500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29166663499999457000 </t>
					<value>       0.01014011610277246500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.29999996799999451000 </t>
					<value>       0.01013745356020402100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.30833330099999445000 </t>
					<value>       0.01013264898173846200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.31666663399999440000 </t>
					<value>       0.01013049571081247300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.32499996699999434000 </t>
					<value>       0.01012778266570245500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.33333329999999428000 </t>
					<value>       0.01012554425851983600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34166663299999422000 </t>
					<value>       0.01012363739795521900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.34999996599999417000 </t>
					<value>       0.01012262184438945100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.35833329899999411000 </t>
					<value>       0.01012114600509797700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.36666663199999405000 </t>
					<value>       0.01011986863786014900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.37499996499999400000 </t>
					<value>       0.01011879051215374700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.38333329799999394000 </t>
					<value>       0.01011779578950754500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39166663099999388000 </t>
					<value>       0.01011681804386580500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.39999996399999382000 </t>
					<value>       0.01011578317127482700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.40833329699999377000 </t>
					<value>       0.01011451581997048300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.41666662999999371000 </t>
					<value>       0.01011334846906139200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.42499996299999365000 </t>
					<value>       0.01011212855272824800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.43333329599999360000 </t>
					<value>       0.01025115705344067900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44166662899999354000 </t>
					<value>       0.01024385104228982300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.44999996199999348000 </t>
					<value>       0.01022517863266136200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.45833329499999342000 </t>
					<value>       0.01020947595026188700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.46666662799999337000 </t>
					<value>       0.01018585182890186100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.47499996099999331000 </t>
					<value>       0.01015914524397283600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.48333329399999325000 </t>
					<value>       0.01014038174372386100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49166662699999319000 </t>
					<value>       0.01012153146021717800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.49999995999999314000 </t>
					<value>       0.01010253764494039400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.50833329299999308000 </t>
					<value>       0.01013475374325856900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.51666662599999302000 </t>
					<value>       0.01012013311719784300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.52499995899999297000 </t>
					<value>       0.01011074778103739900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.53333329199999291000 </t>
					<value>       0.01010208903725831400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54166662499999285000 </t>
					<value>       0.01009558824180925100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.54999995799999279000 </t>
					<value>       0.01008423547273316400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.55833329099999274000 </t>
					<value>       0.01007480885681649600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.56666662399999268000 </t>
					<value>       0.01006859997652546200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.57499995699999262000 </t>
					<value>       0.01006385210281875000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.58333328999999257000 </t>
					<value>       0.01006027083116269000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59166662299999251000 </t>
					<value>       0.01007131049145675200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.59999995599999245000 </t>
					<value>       0.01005876040142620500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.60833328899999239000 </t>
					<value>       0.01005524135364713000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.61666662199999234000 </t>
					<value>       0.01005159534761725600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.62499995499999228000 </t>
					<value>       0.01004858044587696300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.63333328799999222000 </t>
					<value>       0.01004579200722044300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64166662099999217000 </t>
					<value>       0.01004325357187534100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.64999995399999211000 </t>
					<value>       0.01011928248801378100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.65833328699999205000 </t>
					<value>       0.01009305331097294800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.66666661999999199000 </t>
					<value>       0.01007217692986803900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.67499995299999194000 </t>
					<value>       0.01005946499992369500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.68333328599999188000 </t>
					<value>       0.01005260878331398100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69166661899999182000 </t>
					<value>       0.01005197689897771200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.69999995199999177000 </t>
					<value>       0.01004835907267684700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.70833328499999171000 </t>
					<value>       0.01004694344420593300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.71666661799999165000 </t>
					<value>       0.01004069700480711600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.72499995099999159000 </t>
					<value>       0.01004476496377881500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.73333328399999154000 </t>
					<value>       0.01004301236170023400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74166661699999148000 </t>
					<value>       0.01004456528424421200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.74999994999999142000 </t>
					<value>       0.01003975620848308500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.75833328299999136000 </t>
					<value>       0.01003808281161778000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.76666661599999131000 </t>
					<value>       0.01003635163193654000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.77499994899999125000 </t>
					<value>       0.01003467760219361800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.78333328199999119000 </t>
					<value>       0.01003305808441519600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79166661499999114000 </t>
					<value>       0.01003206054837713100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.79999994799999108000 </t>
					<value>       0.01002394518756775900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.80833328099999102000 </t>
					<value>       0.01002331499885015400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.81666661399999096000 </t>
					<value>       0.01002275271649547300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.82499994699999091000 </t>
					<value>       0.01002227847395153200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.83333327999999085000 </t>
					<value>       0.01002185029173161300 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84166661299999079000 </t>
					<value>       0.01002154129415594600 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.84999994599999074000 </t>
					<value>       0.01002123727811039500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.85833327899999068000 </t>
					<value>       0.01002099942196511500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.86666661199999062000 </t>
					<value>       0.01002076960281067900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.87499994499999056000 </t>
					<value>       0.01002059292719507100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.88333327799999051000 </t>
					<value>       0.01002037714762203000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89166661099999045000 </t>
					<value>       0.01002014781153758900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.89999994399999039000 </t>
					<value>       0.01001989385660787200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.90833327699999034000 </t>
					<value>       0.01001960496354823200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.91666660999999028000 </t>
					<value>       0.01001927444674966000 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.92499994299999022000 </t>
					<value>       0.01001887615417083400 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.93333327599999016000 </t>
					<value>       0.01001843241515723900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94166660899999011000 </t>
					<value>       0.01001795394928958200 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.94999994199999005000 </t>
					<value>       0.01001742411735572800 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.95833327499998999000 </t>
					<value>       0.01001687748937215100 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.96666660799998994000 </t>
					<value>       0.01001631790842868700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.97499994099998988000 </t>
					<value>       0.01001576699849197700 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.98333327399998982000 </t>
					<value>       0.01001523774711977900 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99166660699998976000 </t>
					<value>       0.01001474120178675500 </value>
				</ControlLinearNode>
				<ControlLinearNode name="">
					<t>       0.99999993999998971000 </t>
					<value>       0.01001429007449587500 </value>
				</ControlLinearNode>
			</x_nodes>
			<min_nodes/>
			<max_nodes/>
			<kp>     100.00000000000000000000 </kp>
			<kv>      20.00000000000000000000 </kv>
		</ControlLinear>
	</objects>
	<groups/>
</ControlSet>

